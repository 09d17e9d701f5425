"""The study report (raisc report, raisc.report): one HTML file, tested in a real browser."""
import os
import shutil
import subprocess
import time

import pytest

import raisc
from raisc import report


def paper(source):
    return source / "results" / "paper"


def browser():
    """A headless Chromium through Selenium, or the reason there is none."""
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        return None, "python3-selenium is not installed (scripts/setup.sh installs it)"
    driver = shutil.which("chromedriver") or "/usr/bin/chromedriver"
    chromium = shutil.which("chromium") or "/usr/bin/chromium"
    if not (os.path.exists(driver) and os.path.exists(chromium)):
        return None, "chromium and chromium-driver are not installed (scripts/setup.sh installs them)"
    opts = webdriver.ChromeOptions()
    opts.binary_location = chromium
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--allow-file-access-from-files"):
        opts.add_argument(a)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    try:
        return webdriver.Chrome(service=Service(driver), options=opts), None
    except Exception as e:  # noqa: BLE001 - any launch failure is a reason to skip, said
        return None, f"headless Chromium did not start: {e}"


@pytest.fixture(scope="module")
def paper_report(tmp_path_factory, request):
    source = request.config.rootpath if False else None  # noqa: F841
    from conftest import SOURCE
    out = tmp_path_factory.mktemp("report") / "report.html"
    t0 = time.perf_counter()
    report.write_report(SOURCE / "results" / "paper", out)
    return out, time.perf_counter() - t0


def test_the_paper_report_is_small_and_complete(paper_report, source):
    out, seconds = paper_report
    size = os.path.getsize(out)
    text = out.read_text()
    print(f"paper report: {size / 1e6:.2f} MB in {seconds:.1f} s")
    assert size <= 5e6
    for fig in ("table4", "table5", "fig6b", "fig9a", "fig10", "fig7_8"):
        assert f'id="fig-{fig}" class="fig"><svg' in text, fig
    for remote in ('src="http', "src='http", 'href="http', "url(http", "@import"):  # nothing fetched from elsewhere
        assert remote not in text, remote
    assert "t4_raisc.csv" in text and "stage t4_raisc" in text


def test_the_paper_report_in_a_browser(paper_report):
    out, _ = paper_report
    drv, why = browser()
    if drv is None:
        pytest.skip(why)
    from selenium.webdriver.common.by import By
    try:
        loads = []  # the fastest of three loads: a machine busy with other work slows one, not the page
        for _ in range(3):
            drv.get(out.as_uri())
            loads.append(drv.execute_script("var t = performance.timing; return t.loadEventEnd - t.navigationStart;"))
        print(f"load event after {loads} ms")
        assert 0 < min(loads) < 2000
        errors = [e for e in drv.get_log("browser") if e["level"] == "SEVERE"]
        assert not errors, errors
        figs = drv.find_elements(By.CSS_SELECTOR, "figure.fig svg")
        assert len(figs) >= 6
        drv.execute_script("document.querySelectorAll('details').forEach(function (d) { d.open = true; });")
        for f in figs:
            box = drv.execute_script("var r = arguments[0].getBoundingClientRect(); return [r.width, r.height];", f)
            assert box[0] > 50 and box[1] > 50, box
        # sorting table4 by its RMS column reorders the rows
        table = drv.find_element(By.XPATH, "//summary[a[text()='table4.csv']]/following-sibling::table")
        col = [th.text for th in table.find_elements(By.TAG_NAME, "th")].index(
            next(th.text for th in table.find_elements(By.TAG_NAME, "th") if th.text.startswith("rms_body_acc_m_s2")))
        values = lambda: [float(r.find_elements(By.TAG_NAME, "td")[col].get_attribute("data-v"))  # noqa: E731
                          for r in table.find_elements(By.CSS_SELECTOR, "tbody tr")]
        before = values()
        table.find_elements(By.TAG_NAME, "th")[col].click()
        after = values()
        assert after == sorted(before) and after != before
        table.find_elements(By.TAG_NAME, "th")[col].click()
        assert values() == sorted(before, reverse=True)
        # a filter hides rows
        box = table.find_element(By.XPATH, "preceding-sibling::input[@class='filter'][1]")
        box.send_keys("raisc")
        shown = [r for r in table.find_elements(By.CSS_SELECTOR, "tbody tr") if r.is_displayed()]
        assert 0 < len(shown) < len(before) and all("raisc" in r.text for r in shown)
        # every link to a CSV resolves
        links = [a.get_attribute("href") for a in drv.find_elements(By.CSS_SELECTOR, "a[href$='.csv']")]
        assert len(links) > 50
        for href in links:
            assert href.startswith("file://") and os.path.exists(href[len("file://"):]), href
    finally:
        drv.quit()


def test_damaged_inputs_are_marked_and_nothing_is_an_error(tmp_path, source):
    d = tmp_path / "copy"
    shutil.copytree(paper(source), d)
    (d / "table4.csv.json").write_text("{ not json")
    text = (d / "t4_lqr.csv").read_text()
    (d / "t4_lqr.csv").write_text(text[: len(text) // 2])  # cut in the middle of a line
    (d / "fig10_psd.csv").write_text("controller,road,frequency_hz\npassive,A\n")
    out = report.write_report(d)
    html = open(out).read()
    assert "sidecar of table4.csv unreadable" in html
    assert 't4_lqr.csv</a>: <span class="mark">unreadable</span>' in html
    assert 'class="unreadable" id="fig-fig10"' in html
    with pytest.raises(raisc.ConfigError, match="no study here"):
        report.write_report(tmp_path / "empty" if (tmp_path / "empty").mkdir() is None else None)


def test_raisc_report_command(tmp_path, source, raisc_bin):
    d = tmp_path / "s"
    (d).mkdir()
    empty = subprocess.run([raisc_bin, "report", str(d)], capture_output=True, text=True)
    assert empty.returncode == 2 and "no study here" in empty.stderr and not (d / "report.html").exists()
    r = subprocess.run([raisc_bin, "report", str(paper(source)), "--out", str(tmp_path / "r.html")], capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "r.html").stat().st_size > 100_000
