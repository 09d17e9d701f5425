#include "studies/workflow/classifier_workflow.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/config/config_error.hpp"
#include "core/io/csv_row.hpp"
#include "core/road/iso8608.hpp"
#include "core/signal/wavelet_packet.hpp"
#include "studies/workflow/paper_reference.hpp"

namespace raisc {

void describe_classifier_training(ClassifierTrainingConfig& t, FieldRegistry& r) {
  r.number("frame", t.model.frame, "s", "classification interval lambda");
  r.number("overlap", t.model.overlap, "-", "frame overlap fraction");
  r.number("rate", t.model.rate, "Hz", "classifier sample rate");
  r.number("cutoff", t.model.cutoff, "Hz", "anti-alias low-pass cut-off");
  r.text("wavelet", t.model.wavelet, "wavelet of the packet decomposition", wavelet_names());
  r.integer("levels", t.model.levels, "-", "wavelet packet levels (candidate bands of rate / 2^(levels+1) Hz)");
  r.integer("features", t.feature_count, "-", "features selected by mRMR");
  r.text("feature_case", t.feature_case, "insensitive (Cs-1), all (Cs-2) or time (Cs-3)", {"insensitive", "all", "time"});
  r.text("signal", t.force_signal, "force the measured signal (\"\": chosen by the insensitive index)",
         {"", "wheel_acc", "body_acc"});
  r.text("method", t.model.method, "pnn (the paper's, trained) or iso_psd (model-based road PSD, no training)",
         classifier_methods());
  r.number_list("speeds", t.speeds, "km/h", "speeds of the training records (default the scenario's)");
  r.list("controllers", t.controllers,
         "designs of the training records: a controller type with its default gains, or TYPE:SET of the "
         "controller database (default the middle class's set)");
  r.number("speed_reference", t.speed_reference, "km/h",
           "scale the features to this speed (VAR by v_ref/v, SRA and RMS by sqrt(v_ref/v)); 0: not scaled");
  r.list("classes", t.model.class_names, "road classes of the training and testing records", iso8608_classes());
  r.number("train_duration", t.train_duration, "s", "training record per class (and per speed and controller)");
  r.number("test_duration", t.test_duration, "s", "testing record per road-controller pair");
  r.number("validation_segment", t.validation_segment, "s", "length of each class in the A-B-C validation run");
  r.seed("seed", t.seed, "seed of every road realisation (a study stage: derived from the study seed and the stage name)");
  r.flag_name("--classifier-seed");
}

void describe_classifier_robustness(RobustnessGrid& g, FieldRegistry& r) {
  r.list("controllers", g.controllers,
         "designs of the cells: a controller type with its default gains, or TYPE:SET of the controller database");
  r.number_list("speeds", g.speeds, "km/h", "vehicle speeds of the cells");
  r.list("classes", g.classes, "road classes of the cells", iso8608_classes());
  r.number("duration", g.duration, "s", "closed-loop record per cell");
  r.seed("seed", g.seed, "seed of the cells' roads (a study stage: derived from the study seed and the stage name)");
  r.flag_name("--robustness-seed");
}

std::vector<ClassifierModel> robustness_models(const ClassifierModel& pnn, const VehicleParams& v) {
  if (pnn.method != "pnn") throw ConfigError("classifier robustness: the model to compare with iso_psd must be a pnn model");
  return {pnn, iso_psd_model(v.sprung_mass, v.unsprung_mass, v.tire_stiffness, pnn)};
}

std::string robustness_csv(const std::vector<RobustnessCell>& cells) {
  std::ostringstream os;
  os << "method,controller,speed_kmh,road_class,road_seed,status,frames,right,wrong,unknown,fraction_right,"
        "run_constraints_ok,run_max_tire_load_ratio\n";
  for (const auto& c : cells) {
    CsvRow r(6);
    r << c.method << c.controller << c.speed_kmh << c.road << seed_text(c.road_seed) << c.status << c.frames << c.right << c.wrong
      << c.unknown;
    if (c.status == "ok" && c.frames > 0) r << c.fraction_right();
    else r.blank();
    if (c.status == "ok") r << c.constraints_ok << c.max_tire_load_ratio;
    else r.blank().blank();
    os << r.str() << '\n';
  }
  return os.str();
}

std::string robustness_summary(const std::vector<RobustnessCell>& cells) {
  std::ostringstream os;
  os.precision(3);
  std::vector<std::string> methods;
  for (const auto& c : cells)
    if (std::find(methods.begin(), methods.end(), c.method) == methods.end()) methods.push_back(c.method);
  for (const auto& m : methods) {
    os << m << ":";
    for (const auto& [group, goal] : {std::pair<std::string, double>{"ABC", 0.95}, {"DE", 0.90}}) {
      double worst = 2;
      std::string where;
      int n = 0, failed = 0, met = 0;
      for (const auto& c : cells) {
        if (c.method != m || group.find(c.road) == std::string::npos) continue;
        ++n;
        if (c.status != "ok" || c.frames == 0) {
          ++failed;
          continue;
        }
        met += c.fraction_right() >= goal;
        if (c.fraction_right() < worst) {
          worst = c.fraction_right();
          std::ostringstream w;
          w << c.controller << " " << c.speed_kmh << " km/h " << c.road;
          where = w.str();
        }
      }
      if (n == 0) continue;
      os << " classes " << group << ": " << met << "/" << n << " cells >= " << goal;
      if (worst <= 1) os << " (lowest " << worst << ", " << where << ")";
      if (failed) os << ", " << failed << " runs failed";
      os << ";";
    }
    os << "\n";
  }
  return os.str();
}

TrainedClassifier train_classifier(const ClassifierTrainingConfig& t, YAML::Node prov) {
  TrainedClassifier c;
  c.model = train_road_classifier(t, c.report);
  const auto& rep = c.report;
  prov["classifier_seed"] = t.seed;
  for (const auto& [k, v] : rep.seeds) prov["road_seeds"][k] = v;
  prov["cv_accuracy"] = rep.cv_accuracy;
  prov["gamma_wheel_acc"] = rep.gamma_wheel;
  prov["gamma_body_acc"] = rep.gamma_body;
  c.model.provenance = prov;
  return c;
}


void add_classifier_files(AtomicFileSet& files, const ClassifierFiles& paths, const TrainedClassifier& c) {
  const ClassifierModel& m = c.model;
  const ClassifierTrainingReport& rep = c.report;
  const std::size_t K = m.class_names.size();
  if (!paths.model.empty()) files.add(paths.model, classifier_text(m));
  if (!paths.scores.empty()) {
    std::ostringstream os;
    os << "dataset,outputs,rcc,irc,rin,precision,recall,f_score,macro_f1";
    for (const auto& k : m.class_names) os << ",precision_" << k << ",recall_" << k << ",f1_" << k;
    os << ",signal,bands,selected_features\n";
    auto row = [&](const DatasetScore& d) {
      const auto& s = d.score;
      CsvRow r(6);
      r << d.name << d.truth.size() << s.rcc << s.irc << s.rin << s.precision << s.recall << s.f_score << s.macro_f1;
      for (std::size_t k = 0; k < K; ++k)
        r << (k < s.class_precision.size() ? s.class_precision[k] : 0.0) << (k < s.class_recall.size() ? s.class_recall[k] : 0.0)
          << (k < s.class_f1.size() ? s.class_f1[k] : 0.0);
      r << m.signal << joined(rep.bands, " ") << joined(rep.selected_features, " ");
      os << r.str() << '\n';
    };
    for (const auto& d : rep.tests) row(d);
    row(rep.validation);
    files.add(paths.scores, os.str());
  }
  if (!paths.fig6a.empty()) {
    std::ostringstream os;
    os << "signal,road,node,frequency_index,f_lo_hz,f_hi_hz,theta,admissible_eq38,chosen\n";
    for (const auto& r : rep.index) {
      const bool chosen = r.signal == m.signal && std::find(rep.bands.begin(), rep.bands.end(), r.node) != rep.bands.end();
      CsvRow row(6);
      row << r.signal << r.road << r.node << frequency_index_of_path(r.node) << r.f_lo << r.f_hi << r.theta << r.admissible
          << chosen;
      os << row.str() << '\n';
    }
    files.add(paths.fig6a, os.str());
  }
  if (!paths.roc.empty()) {
    std::ostringstream os;
    os << "class,threshold,fpr,tpr\n";
    for (const auto& q : rep.roc) {
      CsvRow row(6);
      row << m.class_names[static_cast<std::size_t>(q.cls)] << q.threshold << q.fpr << q.tpr;
      os << row.str() << '\n';
    }
    files.add(paths.roc, os.str());
  }
  if (!paths.confusion.empty()) {
    std::ostringstream os;
    os << "dataset,true_class,predicted_class,count\n";
    for (const DatasetScore* s : {&rep.tests.back(), &rep.validation})
      for (std::size_t i = 0; i < s->score.confusion.size(); ++i)
        for (std::size_t j = 0; j < s->score.confusion.size(); ++j)
          os << s->name << ',' << m.class_names[i] << ',' << m.class_names[j] << ',' << s->score.confusion[i][j] << '\n';
    files.add(paths.confusion, os.str());
  }
  if (!paths.validation.empty()) {
    std::ostringstream os;
    os << "t_s,true_class,estimated_class";
    for (const auto& k : m.class_names) os << ",p_" << k;
    os << '\n';
    const DatasetScore& v = rep.validation;
    for (std::size_t i = 0; i < v.times.size(); ++i) {
      CsvRow row(6);
      row << v.times[i] << m.class_names[static_cast<std::size_t>(v.truth[i])]
          << (v.predicted[i] >= 0 ? m.class_names[static_cast<std::size_t>(v.predicted[i])] : std::string("none"));
      // A frame without an output has no probabilities: the fields stay empty.
      for (std::size_t k = 0; k < K; ++k)
        if (v.probabilities[i].empty()) row.blank();
        else row << v.probabilities[i][k];
      os << row.str() << '\n';
    }
    files.add(paths.validation, os.str());
  }
}

std::string classifier_summary(const TrainedClassifier& c) {
  const auto& rep = c.report;
  const auto& all = rep.tests.back().score;
  std::ostringstream os;
  os.precision(4);
  auto paper = [](const char* key) {
    const std::string t = paper_text({"classifier", key});
    return t.empty() ? std::string("none") : t;
  };
  if (c.model.method == "iso_psd")
    os << "method iso_psd (no training: the road PSD of the " << c.model.iso.sprung_mass << " kg / "
       << c.model.iso.unsprung_mass << " kg / " << c.model.iso.tire_stiffness << " N/m car)";
  else
    os << "signal " << c.model.signal << " (gamma wheel " << rep.gamma_wheel << ", body " << rep.gamma_body << "), bands "
       << joined(rep.bands, " ") << ", selected " << joined(rep.selected_features, " ") << ", sigma " << c.model.pnn.sigma
       << " (CV accuracy " << rep.cv_accuracy << ")";
  os << "\n  testing F-score " << all.f_score << " (paper "
     << paper("f_score_testing") << "), macro-F1 " << all.macro_f1 << ", validation F-score "
     << rep.validation.score.f_score << " (paper " << paper("f_score_validation") << "), " << rep.train_seconds << " s";
  return os.str();
}

}  // namespace raisc
