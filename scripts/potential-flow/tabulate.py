#!/usr/bin/env python3
"""Tabulates the NEMOH runs of run-nemoh-box.sh into tests/data/potential_flow/box_barge_nemoh.csv.

Reads OUT_DIR/mesh_*/w_*/results/{RadiationCoefficients,ExcitationForce,FKForce}.tec (NEMOH
v2.03 postProc output, time factor e^{-i w t}), solves the 6x6 equations of motion with the
box's closed-form hydrostatics and rigid-body inertia about the CG, runs the checks stated in
the header and writes the finest mesh's table. Called by run-nemoh-box.sh:

    tabulate.py OUT_DIR CSV NEMOH_SOURCE_DIR "command that regenerated the file"
"""
import cmath
import glob
import math
import os
import re
import subprocess
import sys

import box

PI = math.pi
RHO, G, L, B, T, M = box.RHO, box.G, box.L, box.B, box.T, box.MASS
V = L * B * T
DOF = ["surge", "sway", "heave", "roll", "pitch", "yaw"]


def read_tec_zones(path):
    """Zones of a NEMOH .tec file: [(title, [row of floats, ...]), ...]."""
    zones = []
    for line in open(path):
        if line.startswith("Zone"):
            zones.append((line, []))
        elif zones and line.strip():
            zones[-1][1].append([float(v) for v in line.split()])
    return zones


def read_case(d):
    """One NEMOH case (one frequency): omega, A[6][6], B[6][6], {heading: [F]}, {heading: [FK]}.
    A[k][j] is force k due to motion j, symmetrised (A_raw is NEMOH's: a panel method gives
    A_kj = A_jk only in the limit); forces are NEMOH's complex amplitudes (e^{-i w t})."""
    A = [[0.0] * 6 for _ in range(6)]
    Bm = [[0.0] * 6 for _ in range(6)]
    for j, (_, rows) in enumerate(read_tec_zones(d + "/results/RadiationCoefficients.tec")):
        w = rows[0][0]
        for k in range(6):
            A[k][j], Bm[k][j] = rows[0][1 + 2 * k], rows[0][2 + 2 * k]

    def forces(name):
        out = {}
        for title, rows in read_tec_zones(d + "/results/" + name):
            beta = round(float(re.search(r"beta\s*=\s*([-0-9.]+)", title).group(1)), 3)
            r = rows[0]
            out[beta] = [cmath.rect(r[1 + 2 * k], r[2 + 2 * k]) for k in range(6)]
        return out

    def sym(X):
        return [[(X[i][j] + X[j][i]) / 2 for j in range(6)] for i in range(6)]

    return dict(w=w, A=sym(A), B=sym(Bm), A_raw=A, B_raw=Bm,
                F=forces("ExcitationForce.tec"), FK=forces("FKForce.tec"))


def read_mesh(d):
    """{period: case} of one mesh directory, and its full-hull panel count."""
    cases = {}
    for c in glob.glob(d + "/w_*"):
        r = read_case(c)
        period = min(box.PERIODS, key=lambda p: abs(2 * PI / p - r["w"]))
        cases[period] = r
    return cases, int(open(d + "/hull.counts").read().split()[2]), os.path.basename(d)[5:]


def transfer(r_case, r):
    """Coefficients and forces moved from reference point O to O + r (r = (0, 0, dz)):
    translations of O are t + r x theta, so A' = P^T A P and F' = P^T F."""
    P = [[float(i == j) for j in range(6)] for i in range(6)]
    rx = [[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]]
    for i in range(3):
        for j in range(3):
            P[i][3 + j] = rx[i][j]

    def ptap(A):
        return [[sum(P[a][i] * A[a][b] * P[b][j] for a in range(6) for b in range(6))
                 for j in range(6)] for i in range(6)]

    out = dict(r_case, A=ptap(r_case["A"]), B=ptap(r_case["B"]))
    for key in ("F", "FK"):
        out[key] = {b: [sum(P[a][i] * f[a] for a in range(6)) for i in range(6)]
                    for b, f in r_case[key].items()}
    return out


def solve(Amat, b):
    """Complex Gaussian elimination with partial pivoting."""
    n = len(b)
    a = [row[:] + [b[i]] for i, row in enumerate(Amat)]
    for c in range(n):
        p = max(range(c, n), key=lambda i: abs(a[i][c]))
        a[c], a[p] = a[p], a[c]
        for i in range(c + 1, n):
            f = a[i][c] / a[c][c]
            for j in range(c, n + 1):
                a[i][j] -= f * a[c][j]
    x = [0j] * n
    for i in reversed(range(n)):
        x[i] = (a[i][n] - sum(a[i][j] * x[j] for j in range(i + 1, n))) / a[i][i]
    return x


def mass_and_stiffness():
    """Rigid-body mass matrix and hydrostatic stiffness of the box, both about the CG."""
    Mm = [[0.0] * 6 for _ in range(6)]
    for i, r in enumerate([None, None, None, box.R_ROLL, box.R_PITCH, box.R_YAW]):
        Mm[i][i] = M if r is None else M * r * r
    KB = T / 2
    gm_t = KB + B * B / (12 * T) - box.KG
    gm_l = KB + L * L / (12 * T) - box.KG
    C = [[0.0] * 6 for _ in range(6)]
    C[2][2] = RHO * G * L * B
    C[3][3] = RHO * G * V * gm_t
    C[4][4] = RHO * G * V * gm_l
    return Mm, C, gm_t, gm_l


def motions(case, beta):
    """Complex motion amplitudes per unit wave amplitude (NEMOH's e^{-i w t}): solve
    [-w^2 (M + A) - i w B + C] X = F."""
    w = case["w"]
    Mm, C, _, _ = mass_and_stiffness()
    K = [[-w * w * (Mm[i][j] + case["A"][i][j]) - 1j * w * case["B"][i][j] + C[i][j]
          for j in range(6)] for i in range(6)]
    return solve(K, case["F"][beta])


def fk_closed_form(k):
    """Froude-Krylov forces of the box about the CG, deep water, NEMOH's convention
    (p = rho g e^{kz} e^{ik(x cos b + y sin b)}, F = -int p n dS): head (180) and beam (90)."""
    a, b, zg = L / 2, B / 2, box.ZG
    ez = (1 - math.exp(-k * T)) / k                                    # int e^{kz} dz
    izz = -1 / k ** 2 + math.exp(-k * T) * (T / k + 1 / k ** 2) - zg * ez  # int (z - zg) e^{kz} dz
    rg = RHO * G
    xs = math.sin(k * a) / k ** 2 - a * math.cos(k * a) / k                # int_0^a x sin kx dx
    ys = math.sin(k * b) / k ** 2 - b * math.cos(k * b) / k
    head = {3: rg * math.exp(-k * T) * B * 2 * math.sin(k * a) / k,
            5: 2j * rg * B * (math.exp(-k * T) * xs + math.sin(k * a) * izz)}
    beam = {2: -2j * rg * L * math.sin(k * b) * ez,
            3: rg * math.exp(-k * T) * L * 2 * math.sin(k * b) / k,
            4: 2j * rg * L * (math.exp(-k * T) * ys + math.sin(k * b) * izz)}
    return head, beam


def haskind(case, j):
    """Radiation damping B_jj from the excitation over all headings (Newman's relation, deep
    water): B_jj = k w / (4 pi rho g^2) int_0^{2 pi} |F_j|^2; |F_j(b)| = |F_j(-b)| (xOz)."""
    w = case["w"]
    k = w * w / G
    betas = sorted(case["F"])
    h = (betas[1] - betas[0]) * PI / 180
    f = [abs(case["F"][b][j]) ** 2 for b in betas]
    simpson = h / 3 * (f[0] + f[-1] + 4 * sum(f[1:-1:2]) + 2 * sum(f[2:-1:2]))
    return k * w / (4 * PI * RHO * G * G) * 2 * simpson


def lead_deg(z):
    """Phase of NEMOH's complex amplitude z (e^{-i w t}) as a lead in e^{+i w t}, degrees."""
    return -math.degrees(cmath.phase(z))


def row(period, case):
    w = case["w"]
    k = w * w / G
    A, Bm = case["A"], case["B"]
    fh, fb = case["F"][180.0], case["F"][90.0]
    xh, xb = motions(case, 180.0), motions(case, 90.0)
    r = dict(period_s=period, omega_radps=2 * PI / period)
    for i, j in [(1, 1), (3, 3), (5, 5), (3, 5)]:
        r[f"A{i}{j}"] = A[i - 1][j - 1]
    for i, j in [(3, 3), (5, 5), (3, 5)]:
        r[f"B{i}{j}"] = Bm[i - 1][j - 1]
    for i, j in [(2, 2), (4, 4), (6, 6), (2, 4)]:
        r[f"A{i}{j}"] = A[i - 1][j - 1]
    for i, j in [(2, 2), (4, 4), (2, 4)]:
        r[f"B{i}{j}"] = Bm[i - 1][j - 1]
    for name, f, i in [("F3_head", fh, 3), ("F5_head", fh, 5), ("F2_beam", fb, 2),
                       ("F3_beam", fb, 3), ("F4_beam", fb, 4)]:
        r[name + "_amp"], r[name + "_phase_deg"] = abs(f[i - 1]), lead_deg(f[i - 1])
    raos = [("heave_rao_head", xh[2], 1), ("pitch_rao_head", xh[4], k),
            ("sway_rao_beam", xb[1], 1), ("heave_rao_beam", xb[2], 1),
            ("roll_rao_beam", xb[3], k)]
    for name, x, scale in raos:
        r[name] = abs(x) / scale
    # Extra columns.
    r["B11"], r["B66"], r["A15"], r["B15"] = Bm[0][0], Bm[5][5], A[0][4], Bm[0][4]
    r["F1_head_amp"], r["F1_head_phase_deg"] = abs(fh[0]), lead_deg(fh[0])
    r["surge_rao_head"] = abs(xh[0])
    for name, x, _ in raos:
        r[name + "_phase_deg"] = lead_deg(x)
    return r


def rel(a, b):
    return abs(a - b) / max(abs(a), abs(b), 1e-30)


def main():
    out, csv, nemoh_dir, command = sys.argv[1:5]
    meshes = sorted((read_mesh(d) for d in glob.glob(out + "/mesh_*")), key=lambda m: m[1])
    for cases, n, _ in meshes:
        missing = set(box.PERIODS) - set(cases)
        if missing:
            sys.exit(f"mesh {n}: no results for periods {sorted(missing)}")
    tables = [({p: row(p, c[p]) for p in box.PERIODS}, n) for c, n, _ in meshes]
    fine, n_fine = tables[-1]
    cols = list(fine[box.PERIODS[0]])
    cases = meshes[-1][0]
    notes = []

    # Convergence: largest change over the periods, between the two finest (and two coarsest).
    def changes(t1, t2, col):
        if col.endswith("phase_deg"):
            return max(abs((t1[p][col] - t2[p][col] + 180) % 360 - 180) for p in box.PERIODS), "deg"
        big = max(abs(t1[p][col]) for p in box.PERIODS)
        d = max(abs(t1[p][col] - t2[p][col]) for p in box.PERIODS)
        pw = max(rel(t1[p][col], t2[p][col]) for p in box.PERIODS
                 if abs(t1[p][col]) > 0.05 * big)
        return (100 * pw, 100 * d / big), "%"

    conv = []
    for col in ("A35", "B35"):
        key, big = col[0], 0.0
        for p in box.PERIODS:
            X = cases[p][key]
            big = max(big, abs(X[2][4]) / math.sqrt(X[2][2] * X[4][4]))
        conv.append(f"#   {col}: zero by fore-aft symmetry; |{col}| < {big:.1e} sqrt({key}33 {key}55) (round-off)")
    diag = {"A24": (1, 3), "B24": (1, 3), "A15": (0, 4), "B15": (0, 4)}
    for col in cols[2:]:
        if col in ("A35", "B35"):
            continue
        if col in diag:
            i, j = diag[col]
            cc = [max(abs(t1[p][col] - t2[p][col]) / math.sqrt(t1[p][col[0] + f"{i+1}{i+1}"] *
                                                                t1[p][col[0] + f"{j+1}{j+1}"])
                      for p in box.PERIODS) for t1, t2 in ((tables[-1][0], tables[-2][0]),
                                                          (tables[-2][0], tables[0][0]))]
            ii, jj = f"{i+1}{i+1}", f"{j+1}{j+1}"
            conv.append(f"#   {col}: {100*cc[0]:.2f} % of sqrt({col[0]}{ii} {col[0]}{jj}) ({100*cc[1]:.2f} %)")
            continue
        (c1, unit) = changes(tables[-1][0], tables[-2][0], col)
        (c0, _) = changes(tables[-2][0], tables[0][0], col)
        if unit == "deg":
            conv.append(f"#   {col}: {c1:.2f} deg ({c0:.2f} deg)")
        else:
            conv.append(f"#   {col}: {c1[0]:.2f} % [{c1[1]:.2f} % of max] ({c0[0]:.2f} %)")

    # Checks.
    asym = {key: max(abs(cases[p][key + "_raw"][i][j] - cases[p][key + "_raw"][j][i]) /
                     math.sqrt(cases[p][key][i][i] * cases[p][key][j][j])
                     for p in box.PERIODS for i, j in [(0, 4), (1, 3)]) for key in "AB"}
    notes.append("reciprocity: NEMOH's A15 vs A51, A24 vs A42 differ by up to "
                 f"{100*asym['A']:.2f} % of sqrt(A11 A55), sqrt(A22 A44); B: {100*asym['B']:.2f} %; "
                 "the table and the RAOs use (A_ij + A_ji)/2")
    bneg = [(p, DOF[i]) for p in box.PERIODS for i in range(6) if cases[p]["B"][i][i] <= 0]
    det = {f"{i+1}{j+1}": min((cases[p]["B"][i][i] * cases[p]["B"][j][j] - cases[p]["B"][i][j] ** 2) /
                              (cases[p]["B"][i][i] * cases[p]["B"][j][j]) for p in box.PERIODS)
           for i, j in [(0, 4), (1, 3), (2, 4)]}
    notes.append("all diagonal B > 0" + (f" EXCEPT {bneg}" if bneg else "") +
                 "; smallest (B_ii B_jj - B_ij^2)/(B_ii B_jj) over the periods: " +
                 ", ".join(f"{k} {v:.4f}" for k, v in det.items()) +
                 " (>= 0 in exact theory; sway-roll is nearly of rank one, as in 2D)")
    bmax = [max(cases[p]["B"][j][j] for p in box.PERIODS) for j in range(6)]
    hk = [max(rel(haskind(cases[p], j), cases[p]["B"][j][j]) for p in box.PERIODS
              if cases[p]["B"][j][j] > 0.01 * bmax[j]) for j in range(6)]
    hk_all = [max(rel(haskind(cases[p], j), cases[p]["B"][j][j]) for p in box.PERIODS) for j in range(6)]
    notes.append("Haskind relation B_jj = k w/(4 pi rho g^2) int_0^2pi |F_j(beta)|^2 dbeta (13 headings 0..180, Simpson, "
                 "mirrored) vs NEMOH's B_jj, largest difference where B_jj > 1 % of its peak: " +
                 ", ".join(f"B{j+1}{j+1} {100*v:.2f} %" for j, v in enumerate(hk)) +
                 " (at all periods: " + ", ".join(f"{100*v:.1f}" for v in hk_all) + " %)")
    fk = {"F3 head": [], "F5 head": [], "F2 beam": [], "F3 beam": [], "F4 beam": []}
    for p in box.PERIODS:
        k = cases[p]["w"] ** 2 / G
        head, beam = fk_closed_form(k)
        for name, ref, nem in [("F3 head", head[3], cases[p]["FK"][180.0][2]),
                               ("F5 head", head[5], cases[p]["FK"][180.0][4]),
                               ("F2 beam", beam[2], cases[p]["FK"][90.0][1]),
                               ("F3 beam", beam[3], cases[p]["FK"][90.0][2]),
                               ("F4 beam", beam[4], cases[p]["FK"][90.0][3])]:
            fk[name].append(abs(nem - ref) / abs(ref))
    notes.append("NEMOH's Froude-Krylov forces vs the closed form for waves travelling to -x "
                 "(180) and +y (90), p = rho g e^{kz} e^{ik(x cos b + y sin b) - i w t}: complex "
                 "difference within " + ", ".join(f"{k} {100*max(v):.2f} %" for k, v in fk.items()))
    chk = out + "/check_ref_origin"
    if os.path.isdir(chk):
        a = transfer(read_case(chk), (0.0, 0.0, box.ZG))
        c = meshes[0][0][4.8]
        d = max(max(rel(a[key][i][j], c[key][i][j]) for key in "AB" for i, j in
                    [(3, 3), (4, 4), (1, 3), (0, 4)]),
                rel(a["F"][90.0][3], c["F"][90.0][3]), rel(a["F"][180.0][4], c["F"][180.0][4]))
        notes.append(f"reference point: NEMOH rerun about the origin (z = 0), moved to the CG by "
                     f"A' = P^T A P, F' = P^T F, agrees with the run about the CG within {100*d:.3f} % "
                     f"(A44 A55 A24 A15, the same B, F4 beam, F5 head; {meshes[0][1]} panels, 4.8 s)")

    # Header.
    try:
        commit = subprocess.run(["git", "-C", nemoh_dir, "rev-parse", "HEAD"], capture_output=True,
                                text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        commit = "unknown"
    Mm, C, gm_t, gm_l = mass_and_stiffness()
    timing = [l.split() for l in open(out + "/timing.txt")] if os.path.exists(out + "/timing.txt") else []
    ref = {3.0: (0.44, 0.64), 4.0: (0.80, 0.87), 4.8: (0.90, 0.93), 6.0: (0.96, 0.97)}
    h = []
    h.append("# Box barge of the reference ship: linear potential-flow reference by NEMOH (BEM), zero speed, deep water.")
    h.append(f"# NEMOH v2.03 (github.com/LHEEA/Nemoh master, commit {commit}), gfortran -O2 via its makefile, single precision.")
    h.append(f"# Mesh of this table: {n_fine} panels on the full hull, nx x ny x nz = {meshes[-1][2].replace('x', ' x ')} along L, across B, over T,")
    h.append("#   spaced as cosines towards the edges (make-box-mesh.py), half of it solved with NEMOH's xOz symmetry;")
    h.append("#   normals out of the body into the fluid. Coarser meshes: "
             + ", ".join(f"{n} ({name})" for _, n, name in meshes[:-1]) + " panels.")
    h.append(f"# Body: box L = {L} m (x = -4.5..4.5), B = {B} m, draft T = m/(rho L B) = {T:.9f} m, m = {M} kg, rho = {RHO} kg/m^3, g = {G} m/s^2;")
    h.append(f"#   CG at x = y = 0, KG = {box.KG} m, z_G = KG - T = {box.ZG:.9f} m above the calm waterline; radii of gyration roll {box.R_ROLL}, pitch {box.R_PITCH}, yaw {box.R_YAW} m.")
    h.append(f"#   Hydrostatics (closed form, about the CG): C33 = rho g L B = {C[2][2]:.6g} N/m, C44 = rho g V GM_T = {C[3][3]:.6g} N m (GM_T = {gm_t:.6f} m),")
    h.append(f"#   C55 = rho g V GM_L = {C[4][4]:.6g} N m (GM_L = {gm_l:.6f} m), C35 = 0. Mass matrix diag(m, m, m, m r_roll^2, m r_pitch^2, m r_yaw^2) about the CG.")
    h.append("# Frames: x forward (bow at +x), y to port, z up, z = 0 at the calm surface. DOF 1-6: surge, sway, heave, roll, pitch, yaw;")
    h.append("#   rotations right-handed about x, y, z through the CG, so pitch > 0 is BOW DOWN (towsim's pitch is nose up: flip the sign of")
    h.append("#   pitch, F5, A15/B15, A35/B35, i.e. add 180 deg to the F5 and pitch phases, to compare).")
    h.append("# Radiation coefficients A_ij (kg, kg m, kg m^2) and B_ij (N s/m, N s, N m s) about the CG (NEMOH run with its rotation axes and moment")
    h.append("#   point at (0, 0, z_G)): force i due to motion j. A35, B35 are zero by fore-aft symmetry (what is left is NEMOH's round-off).")
    h.append("# Waves: heading = NEMOH's beta = direction the waves travel, from +x towards +y. head = 180 deg (travelling to -x, meeting the")
    h.append("#   bow first), beam = 90 deg (travelling to +y, from starboard). Checked: NEMOH's incident potential (Common/Environment.f90)")
    h.append("#   and its Froude-Krylov forces match the closed form for these directions (see checks). So in long head waves F5_head lags")
    h.append("#   F3_head by 90 deg: the bow-down moment peaks a quarter period after the crest passed x = 0.")
    h.append("# Excitation F (Froude-Krylov + diffraction) per unit wave amplitude, N/m and N m/m, about the CG.")
    h.append("# Phases: in degrees, as a LEAD over the incident elevation at x = y = 0 with time factor e^{+i w t}: with eta(0,0,t) = a cos(w t),")
    h.append("#   a quantity is |Q| a cos(w t + phase) (towsim's convention). NEMOH's own time factor is e^{-i w t}: phase = -angle(NEMOH value).")
    h.append("# RAOs from [-w^2 (M + A) - i w B + C] X = F (full 6x6, no extra damping), solved here: heave_rao = |heave|/a, sway_rao = |sway|/a,")
    h.append("#   pitch_rao = |pitch|/(k a), roll_rao = |roll|/(k a), k = w^2/g. NEMOH v2.03's postprocessor computes no RAOs (its Compute_RAOs")
    h.append("#   returns zeros), so there is nothing of NEMOH's to compare them with. Roll in beam seas has no viscous damping here.")
    h.append("# Sanity checks:")
    for p, (hv, pt) in ref.items():
        r = fine[p]
        h.append(f"#   T = {p:4} s: heave RAO {r['heave_rao_head']:.3f} (earlier independent NEMOH run {hv:.2f}), "
                 f"pitch RAO {r['pitch_rao_head']:.3f} ({pt:.2f}), A33 {r['A33']/1000:.2f} t")
    h.append(f"#   A33 {fine[3.0]['A33']/1000:.2f} t at 3 s and {fine[12.0]['A33']/1000:.2f} t at 12 s (earlier run 17.4, 32.7 t); "
             f"at 12 s heave RAO {fine[12.0]['heave_rao_head']:.3f}, pitch RAO {fine[12.0]['pitch_rao_head']:.3f} (-> 1 for long waves);")
    r12 = fine[12.0]
    h.append(f"#   beam seas at 12 s: sway {r12['sway_rao_beam']:.3f}, heave {r12['heave_rao_beam']:.3f}, roll {r12['roll_rao_beam']:.3f} (-> 1)")
    for n in notes:
        h.append("#   " + n)
    vol = volume(finest_dir(out, n_fine))
    h.append(f"#   displaced volume from the mesh (closed by z = 0, NEMOH's normals) {vol:.6f} m^3 vs L B T = {V:.6f} m^3")
    h.append(f"# Mesh convergence, largest relative change over the periods between {tables[-2][1]} and {n_fine} panels [and that change")
    h.append(f"#   over the column's largest |value|] (in brackets (): between {tables[0][1]} and {tables[-2][1]}); rows where |value| < 5 % of the")
    h.append("#   column's largest are left out of the first number; phases in degrees:")
    h.extend(conv)
    if timing:
        h.append("# Run time (2 cores shared with a build, 2 cases at a time, niced), cumulative: " +
                 ", ".join(f"{t[1]} mesh {t[4]} s" for t in timing))
    h.append(f"# Regenerate: {command}   (NEMOH source as {nemoh_dir}; see the script's header)")
    with open(csv, "w") as f:
        f.write("\n".join(h) + "\n")
        f.write(",".join(cols) + "\n")
        for p in box.PERIODS:
            f.write(",".join(f"{fine[p][c]:.7g}" for c in cols) + "\n")
    print("\n".join(h))


def finest_dir(out, n_panels):
    return [d for d in glob.glob(out + "/mesh_*")
            if int(open(d + "/hull.counts").read().split()[2]) == n_panels][0]


def volume(d):
    """Displaced volume int z n_z dS of the half-hull mesh in d (closed by z = 0), doubled,
    with NEMOH's normals ((P2-P1) x (P4-P2) + (P4-P3) x (P2-P3)) / 2 per panel."""
    lines = [l.split() for l in open(d + "/hull.dat")][1:]
    end = next(i for i, l in enumerate(lines) if l[0] == "0")
    pts = {int(l[0]): [float(v) for v in l[1:]] for l in lines[:end]}

    def crz(a, b, c, d):   # z of (b - a) x (d - c)
        return (b[0] - a[0]) * (d[1] - c[1]) - (b[1] - a[1]) * (d[0] - c[0])

    vol = 0.0
    for l in lines[end + 1:]:
        if l[0] == "0":
            break
        X = [pts[int(j)] for j in l]
        nz = (crz(X[0], X[1], X[1], X[3]) + crz(X[2], X[3], X[2], X[1])) / 2
        vol += sum(x[2] for x in X) / 4 * nz
    return 2 * vol


if __name__ == "__main__":
    main()
