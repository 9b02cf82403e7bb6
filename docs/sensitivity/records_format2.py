#!/usr/bin/env python3
"""Convert the sensitivity study's point records of format 1 to format 2, once.

Format 1 kept each claim's numbers only inside its `measured` text ("77.4 ± 1.9 (std, n = 3)"), as the
report printed them. Format 2 keeps them as quantities {value, se, n, dof, unit}, the data that
`sawtooth sensitivity` judges with the rules of scenes/claims.yaml. This script read those texts for
the records that predate format 2; its numbers carry the printed rounding (one decimal of a mean and
of its SD). It is not part of the program, which never reads numbers back from text.

Usage: python3 docs/sensitivity/records_format2.py docs/sensitivity/points
"""
import glob, json, math, os, re, sys

NUM = r"(-?[0-9.]+)"
SPREAD = NUM + r" ± " + NUM + r" \(std, n = ([0-9]+)\)"


def mean_q(m, unit):
    mean, sd, n = float(m.group(1)), float(m.group(2)), int(m.group(3))
    return {"value": mean, "se": sd / math.sqrt(n) if n > 1 else None, "n": n, "dof": n - 1 if n > 1 else None,
            "unit": unit}


def spread_after(text, label, unit):
    m = re.search(re.escape(label) + r"\s*" + SPREAD, text)
    return mean_q(m, unit) if m else None


def welch(a, b, unit):
    u, v = a["se"] ** 2, b["se"] ** 2
    den = u * u / a["dof"] + v * v / b["dof"]
    dof = (u + v) ** 2 / den if den > 0 else min(a["dof"], b["dof"])
    return {"value": a["value"] - b["value"], "se": math.sqrt(u + v), "n": a["n"] + b["n"], "dof": dof, "unit": unit}


def points_n(text, symbol, keep):
    total = 0
    for m in re.finditer(re.escape(symbol) + r" = " + NUM + r": " + SPREAD, text):
        if keep(float(m.group(1))):
            total += int(m.group(4))
    return total


def slope_change(text, label, factor, n):
    m = re.search(re.escape(label) + r" " + NUM + r" ± " + NUM + r" \(SE\)", text)
    if not m or n < 3:
        return None
    return {"value": float(m.group(1)) * factor, "se": float(m.group(2)) * abs(factor), "n": n, "dof": n - 2,
            "unit": "percentage points"}


def convert_claims(claims):
    out = {}
    def put(cid, quantities, old):
        entry = {"quantities": {k: v for k, v in quantities.items() if v is not None}, "measured": old.get("measured", "")}
        if "verdict" in old:
            entry["verdict"] = old["verdict"]
            entry["rule"] = old.get("rule", "")
        out[cid] = entry
    for cid, c in claims.items():
        t = c.get("measured", "")
        if cid == "saturation":
            h, v = t.split("vertical:")[0], "vertical:" + t.split("vertical:")[1]
            put(cid, {"t90_horizontal": spread_after(h, "t90 =", "s"), "t90_vertical": spread_after(v, "t90 =", "s")}, c)
            put("growth_same", {"growth_horizontal": spread_after(h, "growth", "percentage points"),
                                "growth_vertical": spread_after(v, "growth", "percentage points")}, {"measured": t})
        elif cid == "dx_sign":
            put(cid, {"dx_horizontal": spread_after(t, "horizontal", "mm"), "dx_vertical": spread_after(t, "vertical", "mm")}, c)
        elif cid == "horizontal_above_vertical":
            qh, qv = spread_after(t, "<q>_t horizontal", "%"), spread_after(t, "vertical", "%")
            put(cid, {"q_difference": welch(qh, qv, "percentage points"), "q_horizontal": qh, "q_vertical": qv}, c)
        elif cid == "kappa_trend":
            n = points_n(t, "κ", lambda k: k <= 0.4 + 1e-9)
            put(cid, {"kappa_rise": slope_change(t, "slope (κ ≤ 0.4) =", 0.4, n)}, c)
        elif cid == "symmetric_teeth":
            put(cid, {"excess_symmetric": spread_after(t, "excess at κ = 0.5:", "percentage points")}, c)
        elif cid == "plate_friction":
            mus = [float(m.group(1)) for m in re.finditer(r"μ = " + NUM + r": ", t)]
            n = points_n(t, "μ", lambda mu: True)
            put(cid, {"plate_friction_change": slope_change(t, "Δ over the range =", 1.0, n)}, c)
        elif cid == "steady_state":
            rate, d = spread_after(t, "exit rate", "beads/s"), spread_after(t, "r2 - r1 =", "beads/s")
            drift = None
            if rate and d and rate["value"] > 0 and d["se"] is not None:
                # The mean of (r2 - r1) over the mean rate: format 1 kept no per-seed rates.
                drift = {"value": d["value"] / rate["value"], "se": d["se"] / rate["value"], "n": d["n"], "dof": d["dof"],
                         "unit": "share of the rate"}
            put(cid, {"exit_rate_drift": drift, "exit_rate": rate}, c)
            put("final_value_immediately", {"exit_q_change": spread_after(t, "Δq_exit_window =", "percentage points")},
                {"measured": t})
        else:
            raise SystemExit("unknown claim " + cid)
    return out


def rounded(x):
    """Floats to 12 significant digits: the sums above leave binary noise below the printed digits."""
    if isinstance(x, float):
        return float("%.12g" % x)
    if isinstance(x, dict):
        return {k: rounded(v) for k, v in x.items()}
    if isinstance(x, list):
        return [rounded(v) for v in x]
    return x


def main(folder):
    files = sorted(glob.glob(os.path.join(folder, "*.json")) + glob.glob(os.path.join(folder, "*", "*.json")))
    for path in files:
        j = json.load(open(path, encoding="utf-8"))
        if j.get("format") != "sawtooth sensitivity point record 1":
            continue
        j["format"] = "sawtooth sensitivity point record 2"
        j["claims"] = convert_claims(j["claims"])
        j["converted_from"] = ("format 1: the quantities were read from each claim's measured text, "
                               "with its printed rounding")
        tmp = path + ".tmp"
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(json.dumps(rounded(j), indent=2, ensure_ascii=False) + "\n")
        os.replace(tmp, path)
        print("converted", path)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "docs/sensitivity/points")
