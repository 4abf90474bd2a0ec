#!/usr/bin/env python3
"""Table of the coarse-graining study (coarse_grain_study.sh; docs/coarse-grain.md).

For every run folder <out>/l<l>_<rule>_s<seed> of `fbvv run`: the packed bed pressure drop
at the lowest ramp level (0.4 m/s) on both branches, the final (defluidized, packed) bed's
height h0 and voidage from bed_snapshot.csv, the semi-analytic fixed-bed Delta P at that
voidage (Ergun integrated over the cone, the dense Gidaspow branch with phi = xi = 1, as
solver/analysis/cone_fixed_bed), u_ms on the defluidization branch (the run's metric), and
the pressure overshoot: the fluidization branch's peak (parabola vertex through the largest
sample and its neighbours, as solver/analysis/ums_extraction) over the defluidization
plateau, minus 1. Then per l and rule the mean and sample standard deviation over the
seeds, and the drift of the mean relative to l = 1.
"""
import csv
import json
import math
import os
import statistics
import sys

D_REAL = 1e-3          # real particle diameter [m]
R_IN = 0.005           # inlet radius [m]
TAN = math.tan(math.radians(15.0))
MU, RHO_G = 1.8e-5, 1.2
U_LOW = 0.4            # the packed level [m/s]


def area(z):
    return math.pi * (R_IN + z * TAN) ** 2


def volume(h):
    r1 = R_IN + h * TAN
    return math.pi * h / 3 * (R_IN * R_IN + R_IN * r1 + r1 * r1)


def centroid(h, n=400):
    """Mean height of a uniform frustum bed of height h [m]."""
    s = sw = 0.0
    for k in range(n):
        z = (k + 0.5) * h / n
        s += z * area(z)
        sw += area(z)
    return s / sw


def bed_height(mean_y):
    """h0 whose frustum centroid is the particles' mean centre height."""
    lo, hi = mean_y, 4 * mean_y
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if centroid(mid) < mean_y:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def fixed_bed_dp(eps, h0, u_in, n=400):
    dp = 0.0
    for k in range(n):
        z = (k + 0.5) * h0 / n
        u = u_in * area(0) / area(z)
        dp += (150 * (1 - eps) ** 2 * MU * u / (eps ** 3 * D_REAL ** 2) +
               1.75 * (1 - eps) * RHO_G * u * u / (eps ** 3 * D_REAL)) * h0 / n
    return dp


def fixed_bed_u_ms(eps, h0, n=400):
    """Inlet velocity where the fixed bed's drag force carries its buoyant weight [m/s]."""
    weight = (2500.0 - RHO_G) * 9.81 * (1 - eps) * volume(h0)

    def drag(u_in):
        f = 0.0
        for k in range(n):
            z = (k + 0.5) * h0 / n
            u = u_in * area(0) / area(z)
            g = (150 * (1 - eps) ** 2 * MU * u / (eps ** 3 * D_REAL ** 2) +
                 1.75 * (1 - eps) * RHO_G * u * u / (eps ** 3 * D_REAL))
            f += g * area(z) * h0 / n
        return f

    lo, hi = 0.0, 10.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if drag(mid) < weight:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def peak(us, dps):
    k = max(range(len(dps)), key=lambda i: dps[i])
    if 0 < k < len(dps) - 1:
        x0, x1, x2 = us[k - 1:k + 2]
        y0, y1, y2 = dps[k - 1:k + 2]
        den = (x0 - x1) * (x0 - x2) * (x1 - x2)
        a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / den
        b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / den
        c = (x1 * x2 * (x1 - x2) * y0 + x2 * x0 * (x2 - x0) * y1 +
             x0 * x1 * (x0 - x1) * y2) / den
        if a < 0:
            xv = -b / (2 * a)
            return c - b * b / (4 * a)
    return dps[k]


def one_run(folder):
    m = {x["name"]: x.get("value") for x in json.load(open(os.path.join(folder, "metrics.json")))["metrics"]}
    rows = list(csv.reader(open(os.path.join(folder, "series", "ramp_curve.csv"))))[1:]
    us = [float(r[0]) for r in rows]
    up = [float(r[1]) for r in rows]
    down = [float(r[2]) for r in rows]
    snap = list(csv.reader(open(os.path.join(folder, "series", "bed_snapshot.csv"))))[1:]
    ys = [float(r[1]) for r in snap]
    rs = [float(r[2]) for r in snap]
    h0 = bed_height(sum(ys) / len(ys))
    solid = sum(4 / 3 * math.pi * r ** 3 for r in rs)
    eps = 1 - solid / volume(h0)
    wa = m["bed_weight_per_area"]
    out = {
        "dp_up": up[0], "dp_down": down[0], "h0": h0, "voidage": eps,
        "dp_fixed_bed": fixed_bed_dp(eps, h0, U_LOW),
        "u_ms": m.get("u_ms_defluidization", float("nan")),
        "parcel_d": 2 * rs[0],
    }
    plateau = m.get("plateau_over_weight", float("nan")) * wa
    out["overshoot"] = peak(us, up) / plateau - 1
    out["dp_down_over_fixed"] = out["dp_down"] / out["dp_fixed_bed"]
    out["u_ms_fixed_bed"] = fixed_bed_u_ms(eps, h0)
    out["u_ms_over_fixed"] = out["u_ms"] / out["u_ms_fixed_bed"]
    return out


def main():
    out, seeds = sys.argv[1], sys.argv[2:] or ["1", "2", "3"]
    keys = ["dp_up", "dp_down", "dp_fixed_bed", "dp_down_over_fixed", "voidage", "h0", "u_ms",
            "u_ms_fixed_bed", "u_ms_over_fixed", "overshoot"]
    groups = [(1, "tensile_strength")] + [(l, r) for l in (2, 4)
                                           for r in ("tensile_strength", "bond_number")]
    stats = {}
    print("per run:")
    print("l rule seed " + " ".join(keys))
    for l, rule in groups:
        vals = {k: [] for k in keys}
        for s in seeds:
            f = os.path.join(out, f"l{l}_{rule}_s{s}")
            if not os.path.exists(os.path.join(f, "metrics.json")):
                continue
            r = one_run(f)
            print(l, rule, s, " ".join(f"{r[k]:.4g}" for k in keys))
            for k in keys:
                vals[k].append(r[k])
        stats[(l, rule)] = vals
    print()
    print("mean +- sample sd over seeds; drift = mean / mean(l = 1) - 1 (voidage and "
          "overshoot: mean - mean(l = 1)); tol = 3 sqrt(s_1^2 + s_l^2), the 3-sigma bound "
          "of the difference of two single-seed runs (relative to the l = 1 mean where the "
          "drift is relative); z = drift / (tol / 3)")
    base = stats[(1, "tensile_strength")]
    absolute = ("voidage", "overshoot")
    for l, rule in groups:
        v = stats[(l, rule)]
        if not v["u_ms"]:
            continue
        n = len(v["u_ms"])
        h0 = statistics.mean(v["h0"])
        print(f"l = {l} {rule} (n = {n}; h0/(l d) = {h0 / (l * D_REAL):.2f}, "
              f"D_in/(l d) = {2 * R_IN / (l * D_REAL):.2f})")
        for k in keys:
            good = [x for x in v[k] if not math.isnan(x)]
            bgood = [x for x in base[k] if not math.isnan(x)]
            mean = statistics.mean(good)
            sd = statistics.stdev(good) if len(good) > 1 else float("nan")
            b = statistics.mean(bgood)
            sb = statistics.stdev(bgood) if len(bgood) > 1 else float("nan")
            if k in absolute:
                drift, tol = mean - b, 3 * math.hypot(sd, sb)
            else:
                drift, tol = mean / b - 1, 3 * math.hypot(sd, sb) / b
            z = drift / (tol / 3) if l > 1 and tol > 0 else float("nan")
            missing = f" ({len(v[k]) - len(good)} not extracted)" if len(good) < len(v[k]) else ""
            print(f"  {k:20s} {mean:10.4g} +- {sd:8.3g} ({100 * sd / abs(mean):5.1f} %)"
                  f"  drift {drift:+.3f}  tol {tol:.3f}  z {z:+5.1f}{missing}")


if __name__ == "__main__":
    main()
