"""Write the regimes fixture: drillcore.regimes.classify on a sample of the standard grid, as plain JSON.

    python tests/data/regimes_sample.py tests/data/regimes_sample.json

The sample: the 10 x 11 rpm x force map of ``regimes.standard_maps(10, 10)`` (rpm 100-25000 and F 0.1-3 N, both
geometric, and 1 N; lambda 1, Table 4.1), the single runs of the chapter-4 speed claims (F = 1 N) and the thesis's
lambda sweep (100 rpm, F = 0.2 N), each classified with the default ClassifyOptions. The committed
``regimes_sample.json`` was written by this script at commit 73aba21, the code before issue 21 (the Python
free-flight loop, scipy's linprog minimum zone), so tests/test_regimes_compiled.py compares today's classify with
the old code's verdicts. Since then the Regime field ``sensitive`` is called ``chaotic`` (the key renamed in the
file, its values as written) and classify tests a verdict by perturbed runs (``variants``): the comparison runs
with ``perturbations=False``, as the code before.
"""

import json
import sys

from drillcore import regimes
from drillcore.repro.ch09_claims import SINGLE_RUN_RPM


def sample():
    grid, base = regimes.standard_maps(10, 10)["rpm_force"][:2]
    cells = [{"rpm": float(n), "force": float(f), "lam": 1.0} for n in grid["rpm"] for f in grid["force"]]
    cells += [{"rpm": float(n), "force": 1.0, "lam": 1.0} for n in SINGLE_RUN_RPM]
    cells += [{"rpm": 100.0, "force": 0.2, "lam": lam} for lam in (2.0, 3.0, 4.0, 5.0)]
    return base, cells


def main(path):
    base, cells = sample()
    rows = [
        dict(cell, regime=regimes.classify(base.replace(**cell), perturbations=False).to_record()) for cell in cells
    ]
    with open(path, "w") as f:
        json.dump({"base": base.label(), "rows": rows}, f, indent=0)
        f.write("\n")


if __name__ == "__main__":
    main(sys.argv[1])
