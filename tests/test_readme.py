"""Every command of the README's usage block runs, top to bottom, as a user would paste it: so the
README cannot drift from the CLI. The commands are made small by the rewrites in SMALL (a smaller
route set, fewer repetitions, epochs and steps), each one named; nothing else is changed, and a
command the rules do not know still runs as written."""

import os
import re
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from procs import viewer_ports

pytestmark = [pytest.mark.slow, pytest.mark.engine]  # tiers: docs/testing.md

ROOT = Path(__file__).resolve().parents[1]
FEW = ["--route-ids", "1773", "2416"]  # two short smoke routes (ParkedObstacle, a stop-sign turn)
TRAIN_FEW = "train_few.yaml"  # the first routes of the shipped train set (collect has no --route-ids)
VERDICT_CODES = {0, 1, 3}  # the gate's pass, regression, inconclusive; 2 (bad input) never


def usage_block() -> list[str]:
    text = (ROOT / "README.md").read_text()
    block = re.search(r"## Usage\n.*?```bash\n(.*?)```", text, re.S)
    assert block, "README.md: no ```bash block under ## Usage"
    lines = [re.split(r"\s+#\s", ln, maxsplit=1)[0].strip() for ln in block.group(1).splitlines()]
    return [ln for ln in lines if ln]


def small(argv: list[str], k: int) -> list[str]:
    """README command `k` with small limits (see the module docstring). A run without --out gets a
    folder of its own: two lines that differ only in their route set would share a default."""
    a = list(argv)
    sub = a[1] if len(a) > 1 else ""
    for i, tok in enumerate(a):
        if a[i - 1] == "--routes" and tok in ("mini54", "bench220"):
            a[i] = "smoke"
        if a[i - 1] == "--reps":
            a[i] = "2"
    if "--address" in a:  # no cluster here: a local Ray of --jobs CPUs
        k = a.index("--address")
        del a[k:k + 2]
    selected = {"--route-ids", "--types", "--abilities"} & set(a)
    if sub in ("run", "pdms") and "smoke" in a and not selected:
        a += FEW
    if sub == "run" and "--out" not in a:
        a += ["--out", f"results/line{k}"]
    if sub == "collect" and "train" in a:
        a[a.index("train")] = TRAIN_FEW
    if sub == "train":
        a += ["--steps", "2"] if "rl" in a else ["--epochs", "1"]
    if sub == "gate":
        a += ["--max-reps", "2"]
    return a


def _listening(port: int) -> bool:
    with socket.socket() as s:
        return s.connect_ex(("127.0.0.1", port)) == 0


def test_every_usage_command_of_the_readme_runs(tmp_path):
    work = tmp_path / "clone"
    work.mkdir()
    shutil.copytree(ROOT / "examples", work / "examples")  # what a clone has beside the commands
    text = (ROOT / "routes" / "train.yaml").read_text()
    cut = [m.start() for m in re.finditer(r"^  - id:", text, re.M)][6]
    (work / TRAIN_FEW).write_text(text[:cut].replace("name: train", "name: train_few", 1))
    lines = usage_block()
    assert len(lines) >= 25
    bin_dir = Path(sys.executable).parent
    for k, line in enumerate(lines):
        words = shlex.split(line)
        env = dict(os.environ, PATH=f"{bin_dir}{os.pathsep}{os.environ.get('PATH', '')}")
        env.pop("PYTHONPATH", None)
        while "=" in words[0]:  # VAR=value before the command
            name, value = words.pop(0).split("=", 1)
            env[name] = value
        assert words[0] == "caad-sim", f"README usage line is not a caad-sim command: {line}"
        argv = small(words, k)
        if "--web" in argv:  # it serves until stopped: it must listen on loopback, then end on SIGTERM
            with viewer_ports():
                assert not _listening(9090)
                proc = subprocess.Popen(argv, cwd=work, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                        text=True, start_new_session=True)
                try:
                    deadline = time.time() + 60
                    while time.time() < deadline and not _listening(9090) and proc.poll() is None:
                        time.sleep(0.2)
                    assert _listening(9090), f"{line}: nothing listens on 127.0.0.1:9090 ({proc.poll()})"
                finally:
                    os.killpg(proc.pid, signal.SIGTERM)
                    out, err = proc.communicate(timeout=30)
            assert proc.returncode == 143, f"{line}: {err[-400:]}"
            continue
        p = subprocess.run(argv, cwd=work, env=env, capture_output=True, text=True, timeout=900)
        ok = VERDICT_CODES if ("--gate" in argv or argv[1] == "gate") else {0}
        assert p.returncode in ok, f"{line}\n  ran as: {shlex.join(argv)}\n  exit {p.returncode}: {p.stderr[-800:]}"
    # what the commands said they write is there
    for path in ("results/mine/summary.json", "results/r/report.html", "ab.html", "shot.png", "1773.mp4",
                 "gate.xml", "ckpt/model.safetensors", "ckpt/plan.onnx", "ckpt-rl/model.safetensors", "data/train/manifest.json"):
        assert (work / path).is_file(), path
