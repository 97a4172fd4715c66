#!/usr/bin/python3
"""Level-ice resistance of icetank towing runs against Lindqvist (1989) and Riska et al. (1997) (docs/validation.md).

    tools/validate_lindqvist.py ICE_SWEEP_DIR [--open-water OW_SWEEP_DIR] [--window-start 1.0]
                                [--window-end 1.25] [--profile SECONDS] [--plot FILE.png] [--runs] [--self-test]
    tools/validate_lindqvist.py SWEEP_DIR --spin

ICE_SWEEP_DIR is the output of `icetank sweep scenarios/sweeps/lindqvist.xml` (9 cases x 3 seeds),
OW_SWEEP_DIR that of `lindqvist_open_water.xml`. For every run (run_NNNN/result.h5) the script

  1. reads the scenario that ran (root attribute scenario_xml): hull, ice, friction, towing speed, seed;
  2. finds the steady window by a fixed rule: the bow meets the ice edge at the first step with a contact
     force (the towed hull moves only along x, so the bow's penetration into the ice is
     x_CoM(t) - x_CoM(first contact)); the window is penetration in [window-start, window-end] x L (default
     1.0 L .. 1.25 L: the whole hull is in the broken channel, the broken ice has had one ship length to
     reach the bottom; ending at 1.25 L rather than 1.5 L takes the dearest third of every run's cost off, for
     a standard error of the ensemble mean about sqrt 2 larger: docs/validation.md "Steady window");
  3. averages over the window: the ice resistance R = -mean(contact_force_x) (the ice load on the hull),
     its split by partner (/timeseries/ice_load_sheet_N, _pieces_N, _submerged_N; docs/output.md) and by
     hull region (bow, shoulder, side, bottom), the share at the crushing limit, the solver's capped steps,
     residual (median / p95, m/s) and error estimate (p95, the quantity the tolerance controls);
     as a cross-check the towing force in ice minus the towing force in open water at the same speed;
  4. groups the runs into cases (h, v): ensemble mean over the seeds, the seed-to-seed standard deviation
     and range, and evaluates PHYSICS.md §4 (Lindqvist; Riska with L_bow = (B/2)/tan(alpha) and
     L_par = L - L_bow - 0.15 L, the built-in ship hull's bow and stern taper) for the same hull and ice;
  5. prints the case table, the split table, the log-log slope of R against h at each speed (least squares
     over the thicknesses) and the verdict on the targets of issue 14 (every case within +-20 % of Lindqvist;
     slopes within +-0.3 of Lindqvist's; R increasing with v at every h; within +-25 % of Riska where the
     hull is inside Riska's validity ranges);
  6. --runs also prints one row per run, with the heave over the window; --profile SECONDS the means of R
     over consecutive blocks of SECONDS from the first contact (how the load builds up).

--spin reports, instead of the tables, how far every run got (steps, simulated time) and the largest floe
angular speed |omega| in its snapshots (the stability check of docs/validation.md; needs snapshots).

--self-test evaluates both formulas on the PHYSICS.md test cases and compares them with the values the C++
tests (tests/fracture/test_level_ice_resistance.cpp, test_riska_resistance.cpp) check; exit status 1 on
mismatch. Needs only Debian packages: python3-h5py, python3-numpy (python3-matplotlib for --plot).
"""
import argparse
import math
import os
import sys
import xml.etree.ElementTree as ET

G = 9.81
SPLIT_PARTS = ("sheet", "pieces", "submerged", "limited", "bow", "shoulder", "side", "bottom")


def lindqvist(L, B, T, phi, alpha, h, v, mu, sigma_f, E, nu, rho_i, rho_w, g=G):
    """(R_c, R_b, R_s, R) of PHYSICS.md §4 [N]; angles in rad, speed v in m/s."""
    psi = math.atan(math.tan(phi) / math.sin(alpha))
    rc = 0.5 * sigma_f * h * h * (math.tan(phi) + mu * math.cos(phi) / math.cos(psi)) / (
        1.0 - mu * math.sin(phi) / math.cos(psi))
    rb = (27.0 / 64.0 * sigma_f * B * h ** 1.5 / math.sqrt(E / (12.0 * (1.0 - nu * nu) * g * rho_w))
          * (math.tan(psi) + mu * math.cos(phi) / (math.sin(alpha) * math.cos(psi))) * (1.0 + 1.0 / math.cos(psi)))
    root = math.sqrt(1.0 / math.sin(phi) ** 2 + 1.0 / math.tan(alpha) ** 2)
    rs = (rho_w - rho_i) * g * h * B * (T * (B + T) / (B + 2.0 * T) + mu * (
        0.7 * L - T / math.tan(phi) - B / (4.0 * math.tan(alpha)) + T * math.cos(phi) * math.cos(psi) * root))
    speed_b = 1.0 + 1.4 * v / math.sqrt(g * h)
    speed_s = 1.0 + 9.4 * v / math.sqrt(g * L)
    return rc, rb, rs, (rc + rb) * speed_b + rs * speed_s, speed_b, speed_s


def riska(L, B, T, L_par, L_bow, phi1_deg, h, v):
    """Riska et al. (1997), PHYSICS.md §4: R = (C1 + C2 v) kN, returned in N (not C1 + C2 v 1000)."""
    c1 = 0.23 * B * L_par * h / (2 * T / B + 1) + (1 + 0.021 * phi1_deg) * (
        4.58 * B * h * h + 1.47 * L_bow * h * h + 0.29 * B * L_bow * h)
    c2 = (1 + 0.063 * phi1_deg) * (18.9 * h ** 1.5 + 0.67 * B * h) + 1.55 * h * (1 + 1.2 * T / B) * B * B / math.sqrt(L)
    return (c1 + c2 * v) * 1000.0


def riska_violations(L, B, T, L_par, L_bow, phi1_deg, alpha_deg):
    """The parameters outside Riska's fitted ranges (PHYSICS.md §4), as text; empty when inside all."""
    out = []
    for name, val, lo, hi in (("alpha", alpha_deg, 15, 55), ("phi1", phi1_deg, 25, 90), ("L", L, 65, 250),
                              ("B", B, 11, 40), ("T", T, 4, 15), ("L_bow/L", L_bow / L, 0.15, 0.40),
                              ("L_par/L", L_par / L, 0.25, 0.75)):
        if not lo - 1e-9 <= val <= hi + 1e-9:
            out.append(f"{name} = {val:.3g} outside {lo}..{hi}")
    return out


def ship_bow_lengths(p):
    """(L_bow, L_par) of the built-in ship hull: the waterline entrance and the rest less the stern taper."""
    l_bow = 0.5 * p["B"] / math.tan(p["alpha"])
    return l_bow, p["L"] - l_bow - 0.15 * p["L"]


def self_test():
    # Oracle: the values tests/fracture/test_level_ice_resistance.cpp checks the C++ code against
    # (L = 100, B = 20, T = 6 m, phi = 30 deg, alpha = 25 deg, h = 1 m, sigma_f = 0.5 MPa, E = 5 GPa, mu = 0.1).
    r = lindqvist(100, 20, 6, math.radians(30), math.radians(25), 1.0, 2.0, 0.1, 5e5, 5e9, 0.3, 900, 1025)
    want = (197730.48381424672, 91204.79047414193, 261522.7312538755, 965733.6495586137)
    ok = all(abs(a - b) <= 1e-9 * abs(b) for a, b in zip(r[:4], want))
    # Riska: PHYSICS.md's test value (L 100, B 20, T 7, L_par 40, L_bow 25, phi1 30 deg, h 1 m, v 2 m/s),
    # the value tests/fracture/test_riska_resistance.cpp checks.
    rr = riska(100, 20, 7, 40, 25, 30, 1.0, 2.0)
    ok = ok and abs(rr - 916569.7941176471) <= 1e-9 * rr
    print("self-test", "ok" if ok else "FAILED", [f"{x:.6f}" for x in r[:4]], f"riska {rr:.6f}")
    return ok


def text(root, path, default=None):
    e = root.find(path)
    if e is None or e.text is None or not e.text.strip():
        if default is None:
            raise SystemExit(f"scenario has no {path}")
        return default
    return float(e.text)


def scenario_parameters(xml_text):
    root = ET.fromstring(xml_text)
    hull = root.find("scene/vessel/builtin_hull")
    if hull is None or hull.get("type") != "ship":
        raise SystemExit("the comparison needs the built-in 'ship' hull (scene/vessel/builtin_hull type=\"ship\")")
    p = {
        "L": float(hull.get("length_m")), "B": float(hull.get("beam_m")), "T": float(hull.get("draft_m")),
        "phi": math.radians(float(hull.get("stem_angle_deg", 25))),
        "alpha": math.radians(float(hull.get("entrance_half_angle_deg", 22.5))),
        "h": text(root, "scene/ice/thickness_m"),
        "sigma_f": text(root, "scene/ice/flexural_strength_Pa", 5e5),
        "E": text(root, "scene/ice/youngs_modulus_Pa", 5e9),
        "nu": text(root, "scene/ice/poisson_ratio", 0.3),
        "rho_i": text(root, "scene/ice/density_kgpm3", 900.0),
        "rho_w": text(root, "scene/fluid/density_kgpm3", 1025.0),
        "mu": text(root, "scene/contact/ice_structure/kinetic_friction", 0.1),
        "v": text(root, "scene/simulation_type/towing/speed_mps"),
        "seed": int(text(root, "simulation/seed", 0)),
    }
    kind = root.find("scene/ice_field")
    p["ice"] = kind is not None and kind.get("kind") == "level"
    return p


def runs(sweep_dir):
    names = sorted(d for d in os.listdir(sweep_dir) if d.startswith("run_"))
    for d in names:
        path = os.path.join(sweep_dir, d, "result.h5")
        if not os.path.exists(os.path.join(sweep_dir, d, "DONE")):
            print(f"# {d}: not complete ({open(os.path.join(sweep_dir, d, 'FAILED')).read().strip()[:200]})"
                  if os.path.exists(os.path.join(sweep_dir, d, "FAILED")) else f"# {d}: not complete")
            continue
        yield d, path


def measure(path, window, np, h5py, profile_s=None):
    with h5py.File(path, "r") as f:
        xml_text = f.attrs["scenario_xml"]
        if isinstance(xml_text, bytes):
            xml_text = xml_text.decode()
        p = scenario_parameters(xml_text)
        t = f["/timeseries/time_s"][...]
        x = f["/timeseries/position_m"][:, 0]
        vx = f["/timeseries/velocity_mps"][:, 0]
        z = f["/timeseries/position_m"][:, 2]
        vz = f["/timeseries/velocity_mps"][:, 2]
        cf = f["/timeseries/contact_force_N"][...]
        jf = f["/timeseries/joint_force_N"][:, 0]
        split = {k: f[f"/timeseries/ice_load_{k}_N"][:, 0] for k in SPLIT_PARTS if f"/timeseries/ice_load_{k}_N" in f}
        converged = f["/counters/solver_converged"][...] if "/counters/solver_converged" in f else np.ones(len(t))
        residual = f["/counters/solver_residual_mps"][...]
        error = f["/counters/solver_error_estimate"][...] if "/counters/solver_error_estimate" in f else np.zeros(len(t))
        ev = f["/events/fracture"]
        ev_t = ev["time_s"][...] if "time_s" in ev else np.zeros(0)
        ev_sheet = ev["level_ice"][...] >= 0 if "level_ice" in ev else np.zeros(0, bool)
    m = {"p": p, "joint_all": float(np.mean(jf)), "v_mean_all": float(np.mean(vx)), "z_end": float(z[-1])}
    if not p["ice"]:
        return m
    touching = np.nonzero(np.linalg.norm(cf, axis=1) > 0)[0]
    if touching.size == 0:
        raise SystemExit(f"{path}: the hull never touches the ice")
    x0 = x[touching[0]]
    pen = x - x0
    if profile_s:
        # Blocks of profile_s seconds from the first contact: mean ice resistance and the penetration spanned.
        k0 = touching[0]
        edges = np.arange(t[k0], t[-1] + 1e-9, profile_s)
        m["profile"] = []
        for a, b in zip(edges[:-1], edges[1:]):
            blk = (t >= a) & (t < b)
            if np.count_nonzero(blk):
                m["profile"].append((float(pen[blk][0]), float(pen[blk][-1]), float(-cf[blk, 0].mean())))
    sel = (pen >= window[0] * p["L"]) & (pen <= window[1] * p["L"])
    if np.count_nonzero(sel) < 10:
        raise SystemExit(f"{path}: the bow reaches only {pen[-1]:.1f} m into the ice; the window needs "
                         f"{window[1] * p['L']:.1f} m (longer duration_s)")
    t0, t1 = t[sel][0], t[sel][-1]
    r = -cf[sel, 0]
    # Standard error of the mean from block means (the load is strongly autocorrelated): 10 blocks.
    blocks = np.array_split(r, 10)
    bm = np.array([b.mean() for b in blocks])
    m.update({
        "R": float(r.mean()), "R_std": float(r.std()), "R_sem": float(bm.std(ddof=1) / math.sqrt(len(bm))),
        "Fz": float(cf[sel, 2].mean()), "joint": float(jf[sel].mean()), "v_mean": float(vx[sel].mean()),
        "window_m": (float(pen[sel][0]), float(pen[sel][-1])), "window_s": (float(t0), float(t1)),
        "sheet_events": int(np.count_nonzero((ev_t >= t0) & (ev_t <= t1) & ev_sheet)),
        "floe_events": int(np.count_nonzero((ev_t >= t0) & (ev_t <= t1) & ~ev_sheet)),
        "distance_m": float(pen[sel][-1] - pen[sel][0]),
        "z_mean": float(z[sel].mean()), "vz_rms": float(np.sqrt(np.mean(vz[sel] ** 2))),
        "split": {k: float(-v[sel].mean()) for k, v in split.items()},
        "capped": float(np.mean(converged[sel] == 0)),
        "res_med": float(np.median(residual[sel])), "res_p95": float(np.percentile(residual[sel], 95)),
        "err_p95": float(np.percentile(error[sel], 95)),
        "p99": float(np.percentile(r, 99)),
    })
    return m


def spin(path, np, h5py):
    """(steps, t_end, max |omega| [rad/s], floe id, time [s], angular drag model, |omega| of that floe in the
    snapshots before and after [rad/s]) of one run."""
    with h5py.File(path, "r") as f:
        xml_text = f.attrs["scenario_xml"]
        if isinstance(xml_text, bytes):
            xml_text = xml_text.decode()
        model = ET.fromstring(xml_text).findtext("scene/fluid/angular_drag_model", "viscous").strip()
        t = f["/timeseries/time_s"][...]
        dt = float(f.attrs["time_step_s"])
        names = sorted(f["/snapshots"].keys(), key=int)
        best = (0.0, -1, float("nan"), -1)
        for j, k in enumerate(names):
            w = f["/snapshots"][k]["angular_velocity_radps"][...]
            if w.size == 0:
                continue
            n = np.linalg.norm(w, axis=1)
            i = int(np.argmax(n))
            if n[i] > best[0]:
                best = (float(n[i]), int(f["/snapshots"][k]["id"][i]), int(k) * dt, j)

        def floe_spin(j):   # |omega| of the record floe in snapshot j (nan: no such snapshot or floe)
            if best[1] < 0 or not 0 <= j < len(names):
                return float("nan")
            snap = f["/snapshots"][names[j]]
            hit = np.nonzero(snap["id"][...] == best[1])[0]
            return float(np.linalg.norm(snap["angular_velocity_radps"][hit[0]])) if hit.size else float("nan")

        around = (floe_spin(best[3] - 1), floe_spin(best[3] + 1))
    return len(t), float(t[-1]), best[0], best[1], best[2], model, around


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("ice_dir", nargs="?")
    ap.add_argument("--open-water", dest="ow_dir")
    ap.add_argument("--window-start", type=float, default=1.0, help="window start, bow penetration / L")
    ap.add_argument("--window-end", type=float, default=1.25, help="window end, bow penetration / L")
    ap.add_argument("--profile", type=float, metavar="SECONDS",
                    help="also print block means of R over SECONDS-long blocks from the first contact")
    ap.add_argument("--plot", help="PNG: simulated and Lindqvist resistance against thickness, per speed")
    ap.add_argument("--spin", action="store_true", help="report run length and the largest floe |omega| only")
    ap.add_argument("--runs", action="store_true", help="also print one row per run, with its heave")
    ap.add_argument("--self-test", action="store_true")
    a = ap.parse_args()
    if a.self_test:
        return 0 if self_test() else 1
    if not a.ice_dir:
        ap.error("ICE_SWEEP_DIR is required (or --self-test)")
    if not self_test():
        return 1
    import h5py
    import numpy as np

    if a.spin:
        for name, path in runs(a.ice_dir):
            n, t_end, w, fid, tw, model, around = spin(path, np, h5py)
            print(f"# spin {name[4:]}: {model} angular drag, {n} steps to t = {t_end:.2f} s, "
                  + (f"largest floe |omega| {w:.2f} rad/s (floe {fid}, t = {tw:.2f} s; {around[0]:.2f} and "
                     f"{around[1]:.2f} rad/s in the snapshots before and after)" if fid >= 0 else "no floe snapshots"))
        return 0
    ow, ow_z = {}, {}
    if a.ow_dir:
        for name, path in runs(a.ow_dir):
            m = measure(path, None, np, h5py)
            ow[round(m["p"]["v"], 9)] = m["joint_all"]
            ow_z[round(m["p"]["v"], 9)] = m["z_end"]
    rows = []
    for name, path in runs(a.ice_dir):
        m = measure(path, (a.window_start, a.window_end), np, h5py, a.profile)
        p = m["p"]
        rc, rb, rs, R, kb, ks = lindqvist(p["L"], p["B"], p["T"], p["phi"], p["alpha"], p["h"], p["v"], p["mu"],
                                          p["sigma_f"], p["E"], p["nu"], p["rho_i"], p["rho_w"])
        tow = m["joint"] - ow[round(p["v"], 9)] if round(p["v"], 9) in ow else float("nan")
        rows.append((name, p, m, rc, rb, rs, R, kb, ks, tow))
    if not rows:
        print("# no finished runs")
        return 1

    # Cases (h, v) with their seeds.
    cases = {}
    for row in rows:
        cases.setdefault((round(row[1]["h"], 9), round(row[1]["v"], 9)), []).append(row)
    table = []
    for (h, v), group in sorted(cases.items()):
        p = group[0][1]
        _, _, _, R_lq, _, _, _, _, _, _ = group[0]
        rc, rb, rs, R_lq, kb, ks = lindqvist(p["L"], p["B"], p["T"], p["phi"], p["alpha"], h, v, p["mu"],
                                             p["sigma_f"], p["E"], p["nu"], p["rho_i"], p["rho_w"])
        l_bow, l_par = ship_bow_lengths(p)
        R_rk = riska(p["L"], p["B"], p["T"], l_par, l_bow, math.degrees(p["phi"]), h, v)
        Rs = np.array([g[2]["R"] for g in group])
        c = {"h": h, "v": v, "n": len(group), "R": float(Rs.mean()),
             "std": float(Rs.std(ddof=1)) if len(Rs) > 1 else float("nan"), "lo": float(Rs.min()), "hi": float(Rs.max()),
             "sem_run": float(np.mean([g[2]["R_sem"] for g in group])),
             "p99": float(np.mean([g[2]["p99"] for g in group])),
             "breaks_per_m": float(np.mean([g[2]["sheet_events"] / g[2]["distance_m"] for g in group])),
             "capped": float(np.mean([g[2]["capped"] for g in group])),
             "res_med": float(np.mean([g[2]["res_med"] for g in group])),
             "res_p95": float(np.mean([g[2]["res_p95"] for g in group])),
             "err_p95": float(np.mean([g[2]["err_p95"] for g in group])),
             "split": {k: float(np.mean([g[2]["split"].get(k, float("nan")) for g in group])) for k in SPLIT_PARTS},
             "lq": R_lq, "lq_break": (rc + rb) * kb, "lq_sub": rs * ks, "rk": R_rk,
             "seeds": sorted(g[1]["seed"] for g in group), "p": p}
        table.append(c)

    print(f"# steady window: bow {a.window_start:g} L .. {a.window_end:g} L into the ice (fixed rule); forces in kN;")
    print("# R_sim: ensemble mean over the seeds, ± the seed-to-seed standard deviation, [range]")
    print("| h [m] | v [m/s] | seeds | sheet breaks / m | R_sim [kN] | p99 [kN] | R_Lindqvist [kN] | R_sim / R_L "
          "| R_Riska [kN] | R_sim / R_R | capped steps | residual median / p95 [m/s] | error estimate p95 |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for c in table:
        print(f"| {c['h']:g} | {c['v']:g} | {c['n']} | {c['breaks_per_m']:.2f} | {c['R'] / 1e3:.0f} ± {c['std'] / 1e3:.0f} "
              f"[{c['lo'] / 1e3:.0f}..{c['hi'] / 1e3:.0f}] | {c['p99'] / 1e3:.0f} | {c['lq'] / 1e3:.0f} | **{c['R'] / c['lq']:.2f}** "
              f"| {c['rk'] / 1e3:.0f} | {c['R'] / c['rk']:.2f} | {100 * c['capped']:.2f} % "
              f"| {c['res_med']:.2g} / {c['res_p95']:.2g} | {c['err_p95']:.2g} |")
    print()
    print("# split of R_sim (ensemble means, kN): by partner (sum = R_sim) against Lindqvist's breaking term "
          "(R_c+R_b)·k_b and submersion term R_s·k_s; by hull region (sum = R_sim); at the crushing limit (subset)")
    print("| h [m] | v [m/s] | sheet | pieces at the water line | pieces submerged | (R_c+R_b)·k_b | R_s·k_s "
          "| bow | shoulder | side | bottom | at crushing limit |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for c in table:
        sp = c["split"]
        print(f"| {c['h']:g} | {c['v']:g} | {sp['sheet'] / 1e3:.0f} | {sp['pieces'] / 1e3:.0f} | {sp['submerged'] / 1e3:.0f} "
              f"| {c['lq_break'] / 1e3:.0f} | {c['lq_sub'] / 1e3:.0f} | {sp['bow'] / 1e3:.0f} | {sp['shoulder'] / 1e3:.0f} "
              f"| {sp['side'] / 1e3:.0f} | {sp['bottom'] / 1e3:.0f} | {sp['limited'] / 1e3:.0f} |")
    print()

    # Targets of issue 14.
    speeds = sorted({c["v"] for c in table})
    thicknesses = sorted({c["h"] for c in table})
    ok_band = all(abs(c["R"] / c["lq"] - 1) <= 0.20 for c in table)
    within = sum(abs(c["R"] / c["lq"] - 1) <= 0.20 for c in table)
    print(f"# target 1, every case within ±20 % of Lindqvist: {'MET' if ok_band else 'NOT MET'} "
          f"({within} of {len(table)}; ratios {min(c['R'] / c['lq'] for c in table):.2f}..{max(c['R'] / c['lq'] for c in table):.2f})")
    slopes_ok = True
    for v in speeds:
        sub = sorted((c for c in table if c["v"] == v), key=lambda c: c["h"])
        if len(sub) < 2:
            continue
        lh = np.log([c["h"] for c in sub])
        s_sim = float(np.polyfit(lh, np.log([c["R"] for c in sub]), 1)[0])
        s_lq = float(np.polyfit(lh, np.log([c["lq"] for c in sub]), 1)[0])
        s_rk = float(np.polyfit(lh, np.log([c["rk"] for c in sub]), 1)[0])
        good = abs(s_sim - s_lq) <= 0.3
        slopes_ok &= good
        print(f"# target 2, log-log slope of R(h) at {v:g} m/s: icetank {s_sim:.2f}, Lindqvist {s_lq:.2f}, "
              f"Riska {s_rk:.2f}: {'within' if good else 'NOT within'} ±0.3 of Lindqvist's")
    mono = True
    for h in thicknesses:
        sub = sorted((c for c in table if c["h"] == h), key=lambda c: c["v"])
        inc = all(b["R"] > x["R"] for x, b in zip(sub, sub[1:]))
        mono &= inc
        loads = ", ".join(f"{c['R'] / 1e3:.0f}" for c in sub)
        at = ", ".join(f"{c['v']:g}" for c in sub)
        print(f"# target 3, R increasing with v at h = {h:g} m: {'yes' if inc else 'NO'} ({loads} kN at {at} m/s)")
    p = table[0]["p"]
    l_bow, l_par = ship_bow_lengths(p)
    viol = riska_violations(p["L"], p["B"], p["T"], l_par, l_bow, math.degrees(p["phi"]), math.degrees(p["alpha"]))
    rk_ok = all(abs(c["R"] / c["rk"] - 1) <= 0.25 for c in table)
    print(f"# target 4, within ±25 % of Riska: {'MET' if rk_ok else 'NOT MET'} "
          f"({sum(abs(c['R'] / c['rk'] - 1) <= 0.25 for c in table)} of {len(table)}); the hull is "
          + ("inside all of Riska's validity ranges" if not viol else "outside Riska's ranges: " + "; ".join(viol))
          + f" (L_bow/L {l_bow / p['L']:.3f}, L_par/L {l_par / p['L']:.3f}, phi1 {math.degrees(p['phi']):g} deg)")
    print(f"# summary: band {'MET' if ok_band else 'NOT MET'}, slopes {'MET' if slopes_ok else 'NOT MET'}, "
          f"speed trend {'MET' if mono else 'NOT MET'}, Riska {'MET' if rk_ok else 'NOT MET'}")

    if a.runs:
        print()
        print("| run | seed | h [m] | v [m/s] | window [s] | sheet breaks | R_sim [kN] | ± sem | tow - open water [kN] "
              "| R_sim / (R_c+R_b)·k_b | F_z,ice / R_sim (up > 0) | capped |")
        print("|---|---|---|---|---|---|---|---|---|---|---|---|")
        for name, p, m, rc, rb, rs, R, kb, ks, tow in rows:
            print(f"| {name[4:]} | {p['seed']} | {p['h']:g} | {p['v']:g} | {m['window_s'][0]:.0f}–{m['window_s'][1]:.0f} "
                  f"| {m['sheet_events']} | {m['R'] / 1e3:.0f} | {m['R_sem'] / 1e3:.0f} | {tow / 1e3:.0f} "
                  f"| {m['R'] / ((rc + rb) * kb):.2f} | {m['Fz'] / m['R']:.2f} | {100 * m['capped']:.2f} % |")
        for name, p, m, *rest in rows:
            tow = rest[-1]
            print(f"# heave {name[4:]} (h {p['h']:g} m, v {p['v']:g} m/s): mean z_CoM {m['z_mean']:.3f} m"
                  + (f" (open water {ow_z[round(p['v'], 9)]:.3f} m)" if round(p['v'], 9) in ow_z else "")
                  + f", rms v_z {m['vz_rms']:.3f} m/s"
                  + (f", tow - open water - R_sim {(tow - m['R']) / 1e3:.0f} kN" if math.isfinite(tow) else ""))
    for name, p, m, *_ in rows:
        if "profile" in m:
            print(f"# profile {name[4:]} (h {p['h']:g} m, v {p['v']:g} m/s), {a.profile:g}-s means of R_sim [kN] at "
                  "bow penetration [m]: " + ", ".join(f"{p0:.0f}–{p1:.0f}: {r / 1e3:.0f}" for p0, p1, r in m["profile"]))
    if ow:
        print("# open-water towing force [kN]: " + ", ".join(f"{v:g} m/s: {f / 1e3:.1f}" for v, f in sorted(ow.items())))
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))

        def panel(ax, key, other, values, label, unit, colour0, title):
            """R against `key` ("h" or "v"), one curve per value of `other`: icetank with its seed range,
            Lindqvist dashed, Riska dotted."""
            for k, val in enumerate(values):
                sub = sorted((c for c in table if c[other] == val), key=lambda c: c[key])
                xs = [c[key] for c in sub]
                col = f"C{colour0 + k}"
                ax.errorbar(xs, [c["R"] / 1e3 for c in sub], yerr=[[(c["R"] - c["lo"]) / 1e3 for c in sub],
                            [(c["hi"] - c["R"]) / 1e3 for c in sub]], fmt="o-", color=col, capsize=3,
                            label=f"icetank {label} {val:g} {unit} (seed range)")
                ax.plot(xs, [c["lq"] / 1e3 for c in sub], "--", color=col, label=f"Lindqvist {label} {val:g} {unit}")
                ax.plot(xs, [c["rk"] / 1e3 for c in sub], ":", color=col, label=f"Riska {label} {val:g} {unit}")
            ax.set_xlabel("ice thickness h [m]" if key == "h" else "towing speed v [m/s]")
            ax.set_ylabel("level-ice resistance [kN]")
            ax.set_title(title)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)

        panel(axes[0], "h", "v", speeds, "v", "m/s", 0, "resistance against thickness")
        panel(axes[1], "v", "h", thicknesses, "h", "m", 3, "resistance against speed")
        fig.tight_layout()
        fig.savefig(a.plot, dpi=110)
        print(f"# plot: {a.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
