#pragma once
// The journal of a stage's finished cases, DIR/.journal/STAGE.csv: what lets
// `raisc run --resume` lose no finished case and never mix two studies.
//
//   line 1:   raisc-journal 2 stage=NAME key=STAGE_HASH binary=BINARY_ID
//   then, per finished case, in completion order:
//             INDEX <TAB> LENGTH <TAB> CHECKSUM <TAB> PAYLOAD <LF>
// LENGTH is the payload's byte count and CHECKSUM its FNV-1a 64 (16 hex
// digits), so every row checks itself. On resume the rows are kept only
// when the header names this stage, this stage hash (the study, profile,
// inputs and build) and this binary; otherwise the whole journal is
// discarded and the stage starts afresh (notice() says why). The first row
// that fails its length, checksum or index (a torn tail after a kill or a
// full disk) is dropped with everything after it, and the file is cut back
// to the last good row before anything is appended. Every append is one
// write(2) whose result is checked; a failed write throws with the errno text.
#include <cstddef>
#include <map>
#include <string>

namespace raisc {

class StageJournal {
 public:
  /// Opens (resume) or starts afresh the journal at `path` for a stage of
  /// `case_count` cases whose identity is (stage, key, binary).
  StageJournal(std::string path, const std::string& stage, const std::string& key, bool resume,
               std::size_t case_count);
  ~StageJournal();
  StageJournal(const StageJournal&) = delete;
  StageJournal& operator=(const StageJournal&) = delete;

  /// The finished cases read back: case index -> payload.
  const std::map<std::size_t, std::string>& rows() const { return rows_; }
  /// Why journal content was discarded, "" when nothing was.
  const std::string& notice() const { return notice_; }
  /// Appends one finished case (not thread-safe: call under a lock).
  void append(std::size_t index, const std::string& payload);
  /// Closes and deletes the journal (the stage's tables are written).
  void remove();

  /// One journal row for a payload (exposed for tests).
  static std::string row(std::size_t index, const std::string& payload);

 private:
  std::string path_, header_;
  int fd_ = -1;
  std::map<std::size_t, std::string> rows_;
  std::string notice_;
};

}  // namespace raisc
