#!/usr/bin/env python3
"""Derived speed figures from a Google Benchmark JSON file (lvtraj_bench --benchmark_out=... with repetitions):
per-evaluation and per-flight times, the ratios (a)/(b) and (c)/(a), flights per second, PSO parallel efficiency.
Uses the fastest repetition ("min", the least disturbed on a shared machine; or "median", "mean") of the CPU time
for single-threaded benchmarks and of the wall time for the optimisers.

usage: benchmarks/summarize.py [min|median|mean] bench.json [more runs' json ...]
"""
import json
import sys

UNIT = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def load(paths, statistic):
    """The chosen aggregate of every benchmark; with several files (runs), the fastest ("min") or the first."""
    runs, ctx = {}, {}
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        ctx = ctx or data.get("context", {})
        for b in data["benchmarks"]:
            name = b.get("run_name", b["name"])
            if b.get("aggregate_name") != statistic:
                continue
            key = "real_time" if name.startswith("optimise") else "cpu_time"
            if name not in runs or (statistic == "min" and b[key] < runs[name][key]):
                runs[name] = b
    return ctx, runs


def seconds(b, key):
    return b[key] * UNIT[b.get("time_unit", "ns")]


def main(paths, statistic="min"):
    ctx, r = load(paths, statistic)

    def get(name):
        for k, b in r.items():
            if k == name or k.startswith(name + "/"):
                return b
        return None

    out = []
    p = out.append
    p(f"statistic over repetitions: {statistic}, {len(paths)} run(s)")
    p(f"machine: {ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz, load {ctx.get('load_avg')}, {ctx.get('date')}")
    p("")
    p("| right-hand side | ns / evaluation | evaluations / s |")
    p("|---|---|---|")
    rhs = {}
    for n in ["lvtraj/cartesian", "lvtraj/inertial_orbit_plane", "lvtraj/planet_fixed", "flat/planet_fixed",
              "flat/cartesian", "oo/planet_fixed", "oo/cartesian"]:
        b = get("rhs/" + n)
        if b is None:
            continue
        per = seconds(b, "cpu_time") / b["states"]  # one iteration evaluates every state once
        rhs[n] = per
        p(f"| {n} | {per * 1e9:.1f} | {1 / per / 1e6:.2f} M |")
    p("")
    p("| full flight (rtol 1e-9) | us / flight | flights / s | RHS / flight | steps | rejected | ns / RHS in flight |")
    p("|---|---|---|---|---|---|---|")
    fl = {}
    for n in ["common/lvtraj/cartesian", "common/lvtraj/inertial_orbit_plane", "common/lvtraj/planet_fixed",
              "common/flat/planet_fixed", "common/oo/planet_fixed", "pad/lvtraj/cartesian",
              "pad/lvtraj/inertial_orbit_plane", "pad/lvtraj/planet_fixed", "pad/flat/planet_fixed",
              "pad/oo/planet_fixed", "pad/oo/cartesian", "pad_odeint/lvtraj/cartesian",
              "pad_odeint/lvtraj/inertial_orbit_plane", "pad_odeint/lvtraj/planet_fixed", "dense/lvtraj/cartesian",
              "dense/lvtraj/inertial_orbit_plane", "dense/lvtraj/planet_fixed"]:
        b = get("flight/" + n)
        if b is None:
            continue
        t = seconds(b, "cpu_time")
        fl[n] = (t, b["rhs_per_flight"])
        p(f"| {n} | {t * 1e6:.1f} | {1 / t:,.0f} | {b['rhs_per_flight']:.0f} | {b['steps']:.0f} | {b['rejected']:.0f} | "
          f"{t / b['rhs_per_flight'] * 1e9:.1f} |")
    p("")
    p("| ratio | per RHS evaluation | per full flight (common start) | per RHS inside the flight |")
    p("|---|---|---|---|")

    def ratio(a_rhs, b_rhs, a_fl, b_fl, label):
        x = rhs[a_rhs] / rhs[b_rhs] if a_rhs in rhs and b_rhs in rhs else float("nan")
        if a_fl in fl and b_fl in fl:
            y = fl[a_fl][0] / fl[b_fl][0]
            z = (fl[a_fl][0] / fl[a_fl][1]) / (fl[b_fl][0] / fl[b_fl][1])
        else:
            y = z = float("nan")
        p(f"| {label} | {x:.2f} | {y:.2f} | {z:.2f} |")

    ratio("lvtraj/planet_fixed", "flat/planet_fixed", "common/lvtraj/planet_fixed", "common/flat/planet_fixed",
          "(a) lvtraj / (b) flat, planet-fixed")
    ratio("oo/planet_fixed", "lvtraj/planet_fixed", "common/oo/planet_fixed", "common/lvtraj/planet_fixed",
          "(c) OO / (a) lvtraj, planet-fixed")
    ratio("lvtraj/planet_fixed", "flat/planet_fixed", "pad/lvtraj/planet_fixed", "pad/flat/planet_fixed",
          "(a) / (b), flights from the pad")
    ratio("oo/planet_fixed", "lvtraj/planet_fixed", "pad/oo/planet_fixed", "pad/lvtraj/planet_fixed",
          "(c) / (a), flights from the pad")
    ratio("lvtraj/cartesian", "flat/cartesian", "pad/lvtraj/cartesian", "pad/oo/cartesian",
          "Cartesian: lvtraj / flat (RHS); lvtraj / OO (flights from the pad)")
    p("")
    p("Step control, from the pad: PI control + steps landed on the atmosphere's kinks against odeint's control")
    p("| formulation | speed-up per flight | RHS before / after | rejected before / after [% of steps tried] |")
    p("|---|---|---|---|")
    for f in ("cartesian", "inertial_orbit_plane", "planet_fixed"):
        a, b = get("flight/pad_odeint/lvtraj/" + f), get("flight/pad/lvtraj/" + f)
        if a is None or b is None:
            continue
        pct = lambda x: 100.0 * x["rejected"] / (x["steps"] + x["rejected"])
        p(f"| {f} | {seconds(a, 'cpu_time') / seconds(b, 'cpu_time'):.2f} | {a['rhs_per_flight']:.0f} / "
          f"{b['rhs_per_flight']:.0f} | {pct(a):.0f} / {pct(b):.0f} |")
    p("")
    p("| pair, from the pad | rtol | us / flight | RHS / flight | steps | rejected |")
    p("|---|---|---|---|---|---|")
    for f in ("cartesian", "planet_fixed"):
        for k in (9, 10, 11, 12):
            for pair in ("dopri5", "fehlberg78"):
                b = get(f"flight/pair/{pair}/{f}/{k}")
                if b is not None:
                    p(f"| {pair}, {f} | 1e-{k} | {seconds(b, 'cpu_time') * 1e6:.1f} | {b['rhs_per_flight']:.0f} | "
                      f"{b['steps']:.0f} | {b['rejected']:.0f} |")
    p("")
    p("| optimisation | wall ms | flights | iterations |")
    p("|---|---|---|---|")
    for n in [f"optimise/max_payload/{f}/neg_log10_rtol/{k}" for f in ("inertial_orbit_plane", "planet_fixed")
              for k in (10, 9)]:
        b = get(n)
        if b is not None:
            p(f"| {n} | {seconds(b, 'real_time') * 1e3:.1f} | {b['flights']:.0f} | {b['iterations']:.0f} |")
    t1 = get("optimise/pso_injection_speed/threads/1")
    t2 = get("optimise/pso_injection_speed/threads/2")
    if t1 is not None and t2 is not None:
        a, b = seconds(t1, "real_time"), seconds(t2, "real_time")
        p(f"| PSO, 840 flights, 1 thread | {a * 1e3:.1f} | {t1['flights']:.0f} | 20 |")
        p(f"| PSO, 840 flights, 2 threads | {b * 1e3:.1f} | {t2['flights']:.0f} | 20 |")
        p("")
        p(f"PSO speed-up {a / b:.2f}, parallel efficiency {a / (2 * b):.2f} (same seed, same result for both)")
    h1 = get("hybrid/pso_vls_alfa_indirect/threads/1")
    h2 = get("hybrid/pso_vls_alfa_indirect/threads/2")
    if h1 is not None and h2 is not None:
        a, b = seconds(h1, "real_time"), seconds(h2, "real_time")
        p(f"VLS-Alfa indirect-phase PSO: {a * 1e3:.1f} ms (1 thread), {b * 1e3:.1f} ms (2 threads), "
          f"parallel efficiency {a / (2 * b):.2f}")
    for n in ("hybrid/total_vls1", "hybrid/total_vls_alfa"):
        fd, exact = get(f"{n}/threads:1/exact:0"), get(f"{n}/threads:1/exact:1")
        if fd is not None and exact is not None:
            a, b = seconds(fd, "cpu_time"), seconds(exact, "cpu_time")
            p(f"{n}, 1 thread: {a * 1e3:.1f} ms CPU with finite differences, {b * 1e3:.1f} ms with exact derivatives "
              f"({a / b:.2f}x); solve evaluations {fd['solve_evaluations']:.0f} / {exact['solve_evaluations']:.0f}, "
              f"derivative calls {exact['derivative_calls']:.0f}")
        b = get(f"{n}/threads:2/exact:1")
        if b is not None:
            p(f"{n}/threads:2: {seconds(b, 'real_time') * 1e3:.1f} ms per complete hybrid run")
    print("\n".join(out))


if __name__ == "__main__":
    args = sys.argv[1:]
    stat = args.pop(0) if args and args[0] in ("min", "median", "mean") else "min"
    main(args or ["build/bench/bench.json"], stat)
