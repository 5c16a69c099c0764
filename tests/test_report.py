"""`caad-sim report`: the HTML page loaded in a real headless Chromium (Debian's chromium and
chromium-driver, driven by selenium): no console error, the numbers of summary.json and of the
gate, every thumbnail decoded, sorting and filtering work, and what a folder holds cannot add
markup or script to the page."""

import json
import shutil
from pathlib import Path
from urllib.parse import unquote, urlparse

import pytest

from caad_sim.cli.main import main
from caad_sim.runner.executor import run_routes
from caad_sim.runner.gate import gate
from caad_sim.scenario.spec import load_route_set
from caad_sim.viz.recorder import RERUN

pytestmark = pytest.mark.engine  # tiers: docs/testing.md

ROUTES = ["1773", "2084", "2416"]
CHROMIUM, CHROMEDRIVER = "/usr/bin/chromium", "/usr/bin/chromedriver"  # .ci/run installs both


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("report")
    smoke = load_route_set("smoke")
    for policy in ("cruise", "idm"):
        run_routes(smoke, policy, str(root / policy), jobs=2, progress=False, rerun=RERUN, route_ids=ROUTES)
    return root


@pytest.fixture(scope="module")
def browser():
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    if not (Path(CHROMIUM).exists() and Path(CHROMEDRIVER).exists()):
        pytest.fail(f"the report is checked in a real browser: {CHROMIUM} and {CHROMEDRIVER} are missing "
                    "(apt-get install chromium chromium-driver; .ci/run installs them)")
    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    # the closed network refuses Chromium's background connections: switch them off
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-dev-shm-usage", "--window-size=1400,1800"):
        opts.add_argument(flag)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=opts)
    yield driver
    driver.quit()


def _load(browser, page):
    browser.get(page.resolve().as_uri())
    errors = [e for e in browser.get_log("browser") if e["level"] in ("SEVERE", "ERROR")]
    assert errors == []
    return browser


def test_report_of_a_comparison_shows_the_numbers_and_the_gate(runs, browser, tmp_path, capsys):
    page = tmp_path / "out" / "report.html"
    assert main(["report", str(runs / "cruise"), str(runs / "idm"), "--out", str(page), "--quiet"]) == 0
    assert "report.html" in capsys.readouterr().err
    b = _load(browser, page)
    for k, policy in enumerate(("cruise", "idm")):
        summary = json.loads((runs / policy / "summary.json").read_text())
        for key in ("driving_score", "success_rate", "comfortness"):
            assert b.find_element("id", f"{key}-{k}").text == f"{summary[key]:.2f}"
    assert b.find_element("id", "gate-verdict").get_attribute("data-verdict") == gate(runs / "cruise", runs / "idm")["verdict"]
    # one thumbnail per failed route run with a recording, each a decoded picture
    failed = sum(not r["success"] for p in ("cruise", "idm")
                 for r in json.loads((runs / p / "summary.json").read_text())["per_route"])
    assert failed > 0
    assert b.execute_script("return Array.from(document.images).filter(i => i.complete && i.naturalWidth > 0).length") \
        == len(b.find_elements("css selector", "img.thumb")) == failed
    links = b.execute_script("return Array.from(document.querySelectorAll('#per-route a')).map(a => a.href)")
    assert len(links) == 2 * len(ROUTES) and all(link.startswith("file://") and link.endswith(".rrd") for link in links)
    for link in links:  # relative links that reach the recordings from where the page lies
        assert Path(unquote(urlparse(link).path)).is_file()
    # sorting by DS (1), then filtering by a type name
    ds = lambda: [float(r.find_elements("tag name", "td")[2].text)  # noqa: E731
                  for r in b.find_elements("css selector", "#per-route tbody tr")]
    b.find_elements("css selector", "#per-route th")[2].click()
    assert ds() == sorted(ds())
    b.find_element("id", "filter").send_keys("ParkedObstacle")
    assert b.find_element("id", "shown").text == "1"


def test_report_of_one_run_with_a_type_selection_is_scored_as_its_own_run(runs, browser, tmp_path):
    page = tmp_path / "one.html"
    assert main(["report", str(runs / "idm"), "--out", str(page), "--types", "ParkedObstacle,NonSignalizedJunctionLeftTurn",
                 "--no-thumbnails", "--quiet"]) == 0
    b = _load(browser, page)
    rows = b.find_elements("css selector", "#per-route tbody tr")
    per_route = {r["route_id"]: r for r in json.loads((runs / "idm" / "summary.json").read_text())["per_route"]}
    kept = [r for r in per_route.values() if r["scenario_type"] in ("ParkedObstacle", "NonSignalizedJunctionLeftTurn")]
    assert len(rows) == len(kept) == 2
    assert b.find_element("id", "driving_score-0").text == f"{sum(r['score_composed'] for r in kept) / 2:.2f}"
    assert b.find_elements("css selector", "img.thumb") == []


def test_what_a_folder_holds_is_text_not_markup(runs, browser, tmp_path):
    folder = tmp_path / "hostile"
    shutil.copytree(runs / "idm", folder)
    run = json.loads((folder / "run.json").read_text())
    run["policy"] = '<img src=x onerror="window.pwned=1"><script>window.pwned=2</script>'
    (folder / "run.json").write_text(json.dumps(run))
    page = tmp_path / "hostile.html"
    assert main(["report", str(folder), "--out", str(page), "--no-thumbnails", "--quiet"]) == 0
    b = _load(browser, page)
    assert b.execute_script("return window.pwned === undefined")
    assert len(b.find_elements("tag name", "script")) == 1  # the page's own
    assert run["policy"] in b.find_element("tag name", "h1").text


def test_report_bad_input_is_one_line(runs, tmp_path, capsys):
    assert main(["report", str(runs / "idm"), "--out", str(tmp_path / "r.pdf")]) == 2
    assert "'--out'" in capsys.readouterr().err and not (tmp_path / "r.pdf").exists()
    assert main(["report", str(runs / "idm"), "--out", str(tmp_path / "r.html"), "--types", "Nope"]) == 2
    assert "'--types'" in capsys.readouterr().err
    assert main(["report", str(tmp_path), "--out", str(tmp_path / "r.html")]) == 2
    assert "checkpoint.json" in capsys.readouterr().err and not (tmp_path / "r.html").exists()


def test_a_trimmed_folder_without_metric_info_still_reports(runs, tmp_path):
    """The gate's baselines keep only the records: the page shows summary.json's Comfortness for
    the whole run, and none for a selection (the per-step frames are not there to score it)."""
    from caad_sim.viz.report import build_report

    folder = tmp_path / "trimmed"
    shutil.copytree(runs / "idm", folder)
    for p in folder.glob("*/metric_info.json"):
        p.unlink()
    saved = json.loads((folder / "summary.json").read_text())
    got = build_report([folder], tmp_path / "t.html", thumbnails=False)["runs"][0]["summary"]
    assert got["comfortness"] == saved["comfortness"] and got["driving_score"] == saved["driving_score"]
    part = build_report([folder], tmp_path / "p.html", types="ParkedObstacle", thumbnails=False)["runs"][0]["summary"]
    assert part["comfortness"] is None and 'id="comfortness-0">n/a<' in (tmp_path / "p.html").read_text()
