"""scripts/compare-draws: two Monte Carlo runs of the same draws held draw by draw.

Identical files and files within the tolerance pass (exit 0); a value off by more than
the tolerance, a changed draw's ok flag, a missing draw or different columns fail
(exit 1), and the largest difference is named with its draw.
Usage: compare_draws_test.py SOURCE_DIR
"""
import os
import subprocess
import sys
import tempfile

HEADER = "draw,seed,ok,speed_1000m_mps,fall_time_s,drift_m,mass_kg\n"
ROWS = [
    "0,11,1,73.25178790418408,32.56931341618268,233.4482531088615,70.65865623675374\n",
    "1,12,1,73.1916675614447,32.57877484625916,228.82374955022044,70.08302046200546\n",
    "2,13,0,nan,nan,nan,0\n",
]


def run(script, a, b, *extra):
    return subprocess.run([script, a, b, *extra], capture_output=True, text=True)


def main():
    script = os.path.join(sys.argv[1], "scripts", "compare-draws")
    failures = []

    def check(what, ok):
        if not ok:
            failures.append(what)

    with tempfile.TemporaryDirectory() as d:
        def write(name, header, rows):
            path = os.path.join(d, name)
            with open(path, "w") as f:
                f.write("# reference line\n" + header + "".join(rows))
            return path

        old = write("old.csv", HEADER, ROWS)
        same = run(script, old, old)
        check("identical files pass", same.returncode == 0 and "3 draws" in same.stdout)
        # 1 + 5e-7 relative on the drift of draw 1: within 1e-6, above 1e-7.
        drift = 228.82374955022044 * (1 + 5e-7)
        near = write("near.csv", HEADER,
                     [ROWS[0], ROWS[1].replace("228.82374955022044", repr(drift)), ROWS[2]])
        r = run(script, old, near)
        check("5e-7 passes at 1e-6", r.returncode == 0 and "drift_m" in r.stdout)
        check("the largest difference is named with its draw", "(draw 1)" in r.stdout)
        r = run(script, old, near, "1e-7")
        check("5e-7 fails at 1e-7", r.returncode == 1 and "ABOVE THE TOLERANCE" in r.stdout)
        flag = write("flag.csv", HEADER, [ROWS[0], ROWS[1].replace(",12,1,", ",12,0,"), ROWS[2]])
        check("a changed ok flag fails", run(script, old, flag).returncode == 1)
        nan = write("nan.csv", HEADER, [ROWS[0].replace("32.56931341618268", "nan")] + ROWS[1:])
        check("a NaN against a number fails", run(script, old, nan).returncode == 1)
        short = write("short.csv", HEADER, ROWS[:2])
        check("a missing draw fails", run(script, old, short).returncode == 1)
        other = write("other.csv", HEADER.replace("drift_m", "drift_x"), ROWS)
        check("different columns fail", run(script, old, other).returncode == 1)
        check("a missing file is a usage error",
              run(script, old, os.path.join(d, "none.csv")).returncode == 2)
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
