"""The Python module's call overhead against the C++ time of the same work: one model
value at each of 1000 angles of attack (Model.value over a numpy array vs a C++ loop of
aero::Model::value), and one flight of the paper's case (sitfly.simulate, with its
trajectory as numpy arrays, vs simulation::build_flight + simulate). The C++ side is
bench_python_overhead (Google Benchmark, bench/python/python_overhead_bench.cpp); both
fly the same request.

    scripts/python bench/python/python_overhead.py [BUILD_DIR]

Prints the median of repeated timings of each side and the overhead (Python - C++) /
C++. The machine may be shared: say so with any figure.
"""

import json
import os
import pathlib
import statistics
import subprocess
import sys
import time

import numpy as np

import sitfly

ROOT = pathlib.Path(__file__).resolve().parents[2]


def median_time_s(fn, repeats, inner=1):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(inner):
            fn()
        times.append((time.perf_counter() - t0) / inner)
    return statistics.median(times)


def cpp_times_s(build_dir):
    exe = build_dir / "bench" / "python" / "bench_python_overhead"
    out = subprocess.run([str(exe), "--benchmark_format=json", "--benchmark_repetitions=5",
                          "--benchmark_report_aggregates_only=true"],
                         capture_output=True, text=True, check=True).stdout
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    times = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            times[b["run_name"]] = b["real_time"] * scale[b["time_unit"]]
    return times


def main():
    build_dir = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ROOT / "build").resolve()
    model = sitfly.load_model(ROOT / "identification" / "sitfly-2010" / "A.json")
    alpha_deg = np.linspace(-20.0, 40.0, 1000)
    py_eval = median_time_s(lambda: model.value("Cx", alpha_deg), repeats=21, inner=50)
    flight = lambda: sitfly.simulate(model).trajectory  # noqa: E731
    flight()
    py_flight = median_time_s(flight, repeats=7)
    cpp = cpp_times_s(build_dir)
    rows = [("1000-point Model.value", py_eval, cpp["BM_ModelValue1000"]),
            ("one flight (paper case)", py_flight, cpp["BM_PaperFlight"])]
    print(f"{'work':<28} {'Python':>12} {'C++':>12} {'overhead':>10}")
    for name, p, c in rows:
        print(f"{name:<28} {p * 1e3:>9.3f} ms {c * 1e3:>9.3f} ms {100 * (p - c) / c:>9.1f} %")
    print(f"({time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, {os.cpu_count()} CPUs, "
          f"load average {os.getloadavg()[0]:.1f}: a shared machine)")


if __name__ == "__main__":
    main()
