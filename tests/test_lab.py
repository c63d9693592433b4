"""`make lab`: JupyterLab starts on notebooks/ as root, and a text twin opens as a notebook (jupytext)."""

import json
import os
import re
import socket
import subprocess
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.notebook
def test_make_lab_serves_the_twins_as_notebooks(tmp_path):
    port = free_port()
    env = dict(os.environ, JUPYTER_RUNTIME_DIR=str(tmp_path / "rt"), JUPYTER_CONFIG_DIR=str(tmp_path / "cfg"))
    proc = subprocess.Popen(
        ["make", "-s", "lab", f"LAB_PORT={port}"],
        cwd=ROOT,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        start_new_session=True,
    )
    try:
        url, log = None, []
        deadline = time.time() + 90
        while time.time() < deadline and url is None:
            line = proc.stdout.readline()
            log.append(line)
            m = re.search(rf"(http://127\.0\.0\.1:{port}/lab\?token=\w+)", line)
            url = m.group(1) if m else None
        assert url, "".join(log)[-3000:]
        token = url.split("token=")[1]
        api = f"http://127.0.0.1:{port}/api/contents/src/ch07_conclusions.py?type=notebook&content=1&token={token}"
        for _ in range(60):  # the URL is printed as the server starts listening
            try:
                model = json.load(urllib.request.urlopen(api, timeout=30))
                break
            except urllib.error.URLError as e:
                if "refused" not in str(e.reason):
                    raise
                time.sleep(0.5)
        assert model["type"] == "notebook"
        cells = model["content"]["cells"]
        assert any("parameters" in c["metadata"].get("tags", []) for c in cells)
    finally:
        os.killpg(proc.pid, 15)
        proc.wait(timeout=30)
        proc.stdout.close()
