#!/usr/bin/python3
"""Self-similar water entry of a 2D symmetric wedge (Dobrovol'skaya 1969).

Problem
-------
A symmetric wedge of deadrise angle beta enters calm water at constant
vertical speed V.  Ideal incompressible fluid, irrotational flow, no gravity,
no surface tension.  The flow is self-similar: with

    X = x/(V t),  Y = y/(V t),  phi = V^2 t Phi(X, Y)        (V = 1 below)

the wedge is fixed in (X, Y): apex at (0, -1), right face Y = -1 + X tan(beta).
Phi is harmonic in the fluid and satisfies

    body face:     dPhi/dn = n . (0, -1)        (n points out of the fluid)
    free surface:  p = 0,
    far field:     Phi -> A Y / r^2 (vertical dipole; Phi ~ 0 on the far
                   free surface).

Method
------
The steady similarity solution is reached by marching in pseudo-time
tau = ln t.  From dx/dt = grad phi and D phi/Dt = |grad phi|^2/2 (Bernoulli
with p = 0) a material free-surface point obeys

    dX/dtau   = grad Phi - X
    dPhi/dtau = |grad Phi|^2 / 2 - Phi

The marching starts from the linearised (Wagner) similarity surface
Y = (X/C) asin(C/X) - 1, C = pi/(2 tan beta), with Phi = 0, and runs with
RK4 until the shape and the body pressure stop changing (tau of 4-5 is
enough; the start is forgotten).  A flat start Y = 0 has a 150 deg
Dirichlet/Neumann corner at B with singular velocity; the Wagner surface
meets the face at 60 deg and has none.  At every RK stage the mixed
boundary-value problem is solved with a boundary-element method:

  * only the right half (X >= 0) is discretised; the Green's function is
    G = ln r + ln r_mirror (mirror about X = 0), so dPhi/dX = 0 on X = 0
    holds exactly;
  * straight panels with linear Phi and dPhi/dn; all panel integrals of
    ln r and d(ln r)/dn are evaluated analytically, so collocation points
    close to a panel (the jet along the body) are treated exactly;
  * collocation at the nodes, free-term coefficients from the rigid-mode
    condition (Phi = 1 gives zero residual);
  * double nodes at the body/free-surface intersection B (Phi known from
    the free surface, dPhi/dn known from the body) and at the far corner F;
  * the domain is closed by a quarter circle of radius R about the origin
    on which the dipole (Robin) condition dPhi/dr = -Phi/R is imposed,
    exact for the leading far-field term Phi = A Y/r^2; the free surface
    ends at F = (R, 0) with Phi = 0 (the far surface value decays like
    X^-4, its elevation like X^-2);
  * free-surface velocities from spline tangential derivatives of Phi and
    the BEM normal flux; at B the flux is replaced by the body condition
    (grad Phi . t_fs from the surface spline, grad Phi . n_body exact), which
    keeps B on the face;
  * the free surface is re-gridded after every step with cubic splines in
    arc length: panels of size ds0 over the jet and the spray root (from B
    out to where the surface is `cut_dist` from the face, plus
    `fine_margin`), growing geometrically (rate eps) towards F; the face
    has the same fine zone, then panels growing to `dsbody`;
  * the thin jet along the face is cut: the outermost free-surface node
    (seen from the far field) in the jet whose surface makes an angle below
    `cut_angle` with the face (angle averaged over +-`cut_win` of arc
    length), or where the jet is thinner than `cut_thick`, is moved onto
    the face and becomes B; the jet tip beyond it is dropped.  Where the
    surface instead folds down onto the face (air gap), the fold touching
    the face becomes B.  The jet carries almost no pressure; vary
    --cut-angle to see that the peak does not move;
  * the step is dtau = cfl / (largest strain rate of the node motion).

Pressure.  At a fixed point phi_t = V^2 (Phi - X . grad Phi), hence

    p / (rho V^2) = -(Phi - X . grad Phi) - |grad Phi|^2 / 2,
    C_p = 2 p / (rho V^2).

On the face grad Phi is built from the spline derivative of the nodal Phi
(tangential part) and the body condition (normal part).  The vertical force
on both faces per unit length is F = 2 cos(beta) * int p ds, i.e.
F / (rho V^3 t) = cos(beta) * int C_p d(s/Vt) over one face.

Run
---
    /usr/bin/python3 tools/wedge_similarity.py --beta 30 --out wedge30.csv
    /usr/bin/python3 tools/wedge_similarity.py --beta 30 --res 1.4 --R 200 \
        --cut-angle 2.5 --tau-end 5 --out fine.csv

`--res` refines all panel sizes together (2 = half the panel size).
The script prints the peak C_p, its position (s/(Vt) from the apex along the
face and z/(Vt) above the still water level), the force coefficient, and the
spray-root and jet-cut positions, and writes a CSV with columns
s_over_Vt, z_over_Vt, cp from the apex to the jet cut.
"""
import os

# The matrices are small; one BLAS thread is faster and leaves the other
# cores alone.
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import math
import time

import numpy as np
from scipy.interpolate import CubicSpline


# ---------------------------------------------------------------------------
# Panel integrals
# ---------------------------------------------------------------------------
def panel_integrals(px, py, x1, y1, x2, y2):
    """Integrals over straight panels P1->P2 of the linear shape functions
    N1 = 1 - xi/L, N2 = xi/L times ln r and times d(ln r)/dn, for every
    field point (px, py).  n = (t_y, -t_x) is the panel normal, outward for
    a boundary traversed with the fluid on the left.  Returns G1, G2, H1, H2
    of shape (points, panels)."""
    dx = x2 - x1
    dy = y2 - y1
    L = np.hypot(dx, dy)
    tx = dx / L
    ty = dy / L
    rx = px[:, None] - x1[None, :]
    ry = py[:, None] - y1[None, :]
    a = rx * tx + ry * ty              # along-panel coordinate of the point
    h = rx * ty - ry * tx              # distance along n
    ua = -a
    ub = L[None, :] - a
    h2 = h * h
    ra = ua * ua + h2
    rb = ub * ub + h2
    # ra (rb) vanishes only with ua (ub), so the clipped logs give the
    # right limits u ln u^2 -> 0
    la = np.log(np.maximum(ra, 1e-300))
    lb = np.log(np.maximum(rb, 1e-300))
    # int d(ln r)/dn dxi = -h int du/(u^2+h^2) = signed angle subtended
    w2x = x2[None, :] - px[:, None]
    w2y = y2[None, :] - py[:, None]
    J0 = np.arctan2(ry * w2x - rx * w2y, -rx * w2x - ry * w2y)
    # int ln r du = 0.5 [u ln(u^2+h^2) - 2u + 2h atan(u/h)],
    # and h [atan(u/h)] = -h J0
    I0 = 0.5 * (ub * lb - ua * la) - L[None, :] - h * J0
    # int u ln r du = 0.25 [(u^2+h^2) ln(u^2+h^2) - (u^2+h^2)]
    I1 = a * I0 + 0.25 * ((rb * lb - rb) - (ra * la - ra))
    J1 = a * J0 - 0.5 * h * (lb - la)
    Lr = L[None, :]
    G2 = I1 / Lr
    G1 = I0 - G2
    H2 = J1 / Lr
    H1 = J0 - H2
    return G1, G2, H1, H2


def graded(total, ds0, eps, dsmax, sfine=0.0):
    """Positions 0..total with spacing ds0 up to sfine, then growing as
    ds0 + eps*(s - sfine), capped at dsmax."""
    s = [0.0]
    while s[-1] < total:
        s.append(s[-1] + min(ds0 + eps * max(s[-1] - sfine, 0.0), dsmax))
    s = np.array(s)
    if len(s) > 2 and (s[-1] - total) > 0.5 * (s[-1] - s[-2]):
        s = s[:-1]
    s *= total / s[-1]
    return s


# ---------------------------------------------------------------------------
# Solver
# ---------------------------------------------------------------------------
class WedgeBEM:
    """Similarity-plane BEM for one deadrise angle; lengths in units of V t,
    angles in degrees.  See the module docstring and main() for the
    parameters."""

    def __init__(self, beta_deg, R=100.0, ds0=0.01, eps=0.06, dsbody=0.05,
                 narc=24, cut_angle=5.0, cut_thick=0.005, cut_dist=0.25,
                 fine_margin=0.3, cut_win=0.05):
        self.beta = math.radians(beta_deg)
        self.R = R
        self.ds0 = ds0
        self.eps = eps
        self.dsbody = dsbody
        self.narc = narc
        self.cut_angle = math.radians(cut_angle)
        self.cut_dist = cut_dist
        self.cut_thick = cut_thick
        self.fine_margin = fine_margin
        self.cut_win = cut_win
        self.body_fine = 0.0
        b = self.beta
        self.tb = np.array([math.cos(b), math.sin(b)])    # up the face
        self.nb = np.array([-math.sin(b), math.cos(b)])   # out of the fluid
        self.qb = -math.cos(b)                             # dPhi/dn on face
        th = np.linspace(-0.5 * math.pi, 0.0, narc + 1)
        self.arc_x = R * np.cos(th)
        self.arc_y = R * np.sin(th)
        self.arc_x[0] = 0.0
        self.arc_x[-1] = R
        self.arc_y[-1] = 0.0

    # -- geometry helpers ---------------------------------------------------
    def face_coord(self, x, y):
        """Distance from the apex along the face, and distance from the
        face into the fluid."""
        rx = x
        ry = y + 1.0
        return rx * self.tb[0] + ry * self.tb[1], -(rx * self.nb[0] + ry * self.nb[1])

    def body_nodes(self, sB):
        d = graded(sB, self.ds0, self.eps, self.dsbody, self.body_fine)
        s = sB - d                                   # from B down to apex
        s[-1] = 0.0
        return s, s * self.tb[0], -1.0 + s * self.tb[1]

    # -- boundary-value problem ---------------------------------------------
    def solve(self, fx, fy, fphi, qfun=None):
        """Mixed boundary-value problem for the free-surface nodes fx, fy
        (from F = (R, 0) to B on the face) carrying Phi = fphi.  qfun(x, y)
        replaces the body flux (used for tests).  Returns the body nodes
        (sb = distance from the apex, descending from B), Phi there, and
        dPhi/dn on the free-surface nodes."""
        R = self.R
        na = self.narc + 1
        nf = len(fx)
        sB, _ = self.face_coord(fx[-1], fy[-1])
        sbod, bx, by = self.body_nodes(sB)
        bx[0] = fx[-1]
        by[0] = fy[-1]
        nbn = len(bx)
        # node order: arc (bottom of the symmetry line to F), free surface
        # (F to B), face (B to apex): counter-clockwise, fluid on the left
        X = np.concatenate([self.arc_x, fx, bx])
        Y = np.concatenate([self.arc_y, fy, by])
        oa, of, ob = 0, na, na + nf
        N = len(X)
        e1 = np.concatenate([np.arange(oa, oa + na - 1),
                             np.arange(of, of + nf - 1),
                             np.arange(ob, ob + nbn - 1)])
        e2 = e1 + 1

        # collocation at every distinct point: F and B are double nodes
        col = np.r_[np.arange(oa, oa + na), np.arange(of + 1, of + nf),
                    np.arange(ob + 1, ob + nbn)]
        cx = X[col]
        cy = Y[col]
        M = len(col)
        G1, G2, H1, H2 = panel_integrals(cx, cy, X[e1], Y[e1], X[e2], Y[e2])
        g1, g2, h1, h2 = panel_integrals(-cx, cy, X[e1], Y[e1], X[e2], Y[e2])
        G1 += g1
        G2 += g2
        H1 += h1
        H2 += h2
        Hn = np.zeros((M, N))
        Gn = np.zeros((M, N))
        # every node starts at most one panel and ends at most one, so plain
        # fancy-index accumulation is safe
        Hn[:, e1] += H1
        Hn[:, e2] += H2
        Gn[:, e1] += G1
        Gn[:, e2] += G2
        # rigid mode: the free term c_i equals the sum of the H row over the
        # closed (mirrored) boundary, so Phi = const gives zero residual
        Hn[np.arange(M), col] -= Hn.sum(axis=1)

        # sum_j Hn_ij Phi_j - sum_j Gn_ij q_j = 0
        phi_known = np.full(N, np.nan)
        phi_known[of:of + nf] = fphi
        phi_known[oa + na - 1] = fphi[0]          # F on the arc side
        phi_known[ob] = fphi[-1]                  # B on the face side
        q_known = np.full(N, np.nan)
        q_known[ob:ob + nbn] = self.qb if qfun is None else qfun(bx, by)
        q_known[oa + na - 1] = -fphi[0] / R       # Robin at F
        # unknowns: Phi on the arc (except F) with q = -Phi/R, Phi on the
        # face (except B), q on the free surface
        narcu = na - 1
        iphi = np.r_[np.arange(oa, oa + narcu), np.arange(ob + 1, ob + nbn)]
        iq = np.arange(of, of + nf)
        A = np.empty((M, len(iphi) + nf))
        A[:, :len(iphi)] = Hn[:, iphi]
        A[:, :narcu] += Gn[:, oa:oa + narcu] / R
        A[:, len(iphi):] = -Gn[:, iq]
        kp = ~np.isnan(phi_known)
        kq = ~np.isnan(q_known)
        rhs = -(Hn[:, kp] @ phi_known[kp]) + Gn[:, kq] @ q_known[kq]
        sol = np.linalg.solve(A, rhs)
        phib = np.empty(nbn)
        phib[0] = fphi[-1]
        phib[1:] = sol[narcu:len(iphi)]
        return dict(sb=sbod, phib=phib, bx=bx, by=by, qf=sol[len(iphi):],
                    arcphi=sol[:narcu])

    # -- velocities -----------------------------------------------------------
    def body_gradient(self, sb, phib):
        """grad Phi on the face nodes (sb descending from B to apex)."""
        s = sb[::-1]
        sp = CubicSpline(s, phib[::-1])
        dphi = sp(s, 1)[::-1]
        gx = dphi * self.tb[0] + self.qb * self.nb[0]
        gy = dphi * self.tb[1] + self.qb * self.nb[1]
        return gx, gy

    def rates(self, fx, fy, fphi):
        """dX/dtau, dY/dtau, dPhi/dtau of the free-surface nodes."""
        r = self.solve(fx, fy, fphi)
        x, y, ph = fx, fy, fphi
        s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(y)))])
        spx, spy, spp = CubicSpline(s, x), CubicSpline(s, y), CubicSpline(s, ph)
        xs, ys, ps = spx(s, 1), spy(s, 1), spp(s, 1)
        js = np.hypot(xs, ys)
        tx, ty = xs / js, ys / js
        dphis = ps / js
        q = r["qf"]
        gx = dphis * tx + q * ty
        gy = dphis * ty - q * tx
        # B: the BEM flux at the corner is the least accurate value; use the
        # free-surface tangential derivative (Phi known there) and the body
        # condition instead.  grad Phi . n_b = q_b exactly, so B stays on the
        # face.
        m = np.array([[tx[-1], ty[-1]], self.nb])
        gx[-1], gy[-1] = np.linalg.solve(m, [dphis[-1], self.qb])
        dx = gx - fx
        dy = gy - fy
        dp = 0.5 * (gx * gx + gy * gy) - fphi
        dx[0] = dy[0] = dp[0] = 0.0          # F fixed, Phi = 0 there
        return dx, dy, dp, r

    def pressure(self, r):
        sb, phib = r["sb"], r["phib"]
        gx, gy = self.body_gradient(sb, phib)
        x, y = r["bx"], r["by"]
        cp = 2.0 * (-(phib - x * gx - y * gy) - 0.5 * (gx * gx + gy * gy))
        return sb[::-1], cp[::-1]               # from the apex upwards

    # -- free-surface management ------------------------------------------
    def regrid(self, fx, fy, fphi):
        """Re-distribute the free-surface nodes (cubic splines in arc
        length), finest over the jet and the spray root."""
        x, y, ph = fx[::-1], fy[::-1], fphi[::-1]        # from B outwards
        s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(y)))])
        # fine panels over the jet and the spray root: from B out to where
        # the surface leaves the face by more than cut_dist, plus a margin
        sf, df = self.face_coord(x, y)
        far = np.nonzero(df > self.cut_dist)[0]
        j = far[0] if len(far) else len(x) - 1
        sfine = s[j] + self.fine_margin
        self.body_fine = max(sf[0] - sf[j], 0.0) + self.fine_margin
        snew = graded(s[-1], self.ds0, self.eps, np.inf, sfine)
        nx = CubicSpline(s, x)(snew)[::-1]
        ny = CubicSpline(s, y)(snew)[::-1]
        nph = CubicSpline(s, ph)(snew)[::-1]
        nx[0], ny[0], nph[0] = self.R, 0.0, 0.0
        nx[-1], ny[-1], nph[-1] = x[0], y[0], ph[0]
        return nx, ny, nph

    def project_B(self, fx, fy):
        sB, _ = self.face_coord(fx[-1], fy[-1])
        fx[-1] = sB * self.tb[0]
        fy[-1] = -1.0 + sB * self.tb[1]

    def apply_cut(self, fx, fy, fphi):
        """Cut the jet and keep the free surface clear of the face near B.

        The jet runs up the face (surface tangent pointing up the face, fluid
        between surface and face).  The outermost node, seen from the far
        field, of the part of the jet that is thinner than cut_thick, or
        whose surface lies within cut_angle of the face, becomes the new
        contact point: it is moved onto the face and the jet tip beyond it is
        dropped.  If instead the surface runs down the face towards B (an air
        gap: the surface folds onto the body) the outermost node closer than
        half a panel to the face becomes the contact point."""
        ns = len(fx)
        x, y = fx, fy
        s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(y)))])
        xs, ys = CubicSpline(s, x)(s, 1), CubicSpline(s, y)(s, 1)
        js = np.hypot(xs, ys)
        tx, ty = xs / js, ys / js
        sfc, d = self.face_coord(x, y)
        up = (tx * self.tb[0] + ty * self.tb[1]) > 0.0
        # angle between surface and face, averaged over about +-cut_win along
        # the surface so that panel-scale wiggles do not trigger the cut
        m = max(1, int(round(self.cut_win / self.ds0)))
        i0 = np.clip(np.arange(ns) - m, 0, ns - 1)
        i1 = np.clip(np.arange(ns) + m, 0, ns - 1)
        dsf = sfc[i1] - sfc[i0]
        ddf = d[i1] - d[i0]
        ang = np.arctan2(np.abs(ddf), np.abs(dsf) + 1e-300)
        up = up & (dsf > 0.0)
        jetc = up & ((d < self.cut_thick) | (ang < self.cut_angle))
        foldc = ~up & (d < 0.5 * self.ds0)
        cand = np.nonzero((d < self.cut_dist) & (jetc | foldc | (d < 0.0)))[0]
        cand = cand[cand < ns - 1]            # B itself is on the face
        if len(cand) == 0:
            return fx, fy, fphi
        k = cand[0]                           # outermost from F
        sP, dP = self.face_coord(fx[k], fy[k])
        nx = np.append(fx[:k], sP * self.tb[0])
        ny = np.append(fy[:k], -1.0 + sP * self.tb[1])
        # Phi at the foot: one step of dPhi/dn = qb across the jet
        nph = np.append(fphi[:k], fphi[k] + (self.qb * dP if up[k] else 0.0))
        return nx, ny, nph

    # -- marching ---------------------------------------------------------------
    def initial(self):
        """Start from the Wagner (linearised) similarity free surface
        Y = (X/C) asin(C/X) - 1, C = pi/(2 tan beta), with Phi = 0.  Unlike
        the flat surface it meets the face at a fluid angle below 90 deg, so
        the start has no corner singularity; the marching forgets it."""
        C = 0.5 * math.pi / math.tan(self.beta)
        u = np.linspace(0.0, math.sqrt(self.R - C), 20001)
        x = C + u * u
        y = x / C * np.arcsin(np.minimum(C / x, 1.0)) - 1.0
        y[-1] = 0.0
        fx, fy = x[::-1], y[::-1]
        fx, fy, fphi = self.regrid(fx, fy, np.zeros_like(fx))
        fx[-1], fy[-1] = C, -1.0 + C * math.tan(self.beta)
        return fx, fy, fphi

    def march(self, tau_end, cfl=0.25, dtau_max=0.05, verbose=True,
              report_every=0.5):
        fx, fy, fphi = self.initial()
        tau = 0.0
        nstep = 0
        next_report = 0.0
        hist = []
        t0 = time.time()
        while tau < tau_end - 1e-12:
            k1 = self.rates(fx, fy, fphi)
            r = k1[3]
            # step limited by the strain rate of the surface-node motion
            ds = np.hypot(np.diff(fx), np.diff(fy))
            du = np.hypot(np.diff(k1[0]), np.diff(k1[1]))
            dtau = min(dtau_max, cfl / max(np.max(du / ds), 1e-9),
                       tau_end - tau)
            if tau >= next_report - 1e-12:
                sc, cp = self.pressure(r)
                i = int(np.argmax(cp))
                hist.append((tau, cp[i], sc[i], sc[-1]))
                if verbose:
                    print(f"tau={tau:7.3f} step={nstep:5d} dtau={dtau:.4f} "
                          f"nfs={len(fx)} nbody={len(sc)} "
                          f"sB={sc[-1]:.4f} cpmax={cp[i]:.4f} s_peak={sc[i]:.4f}"
                          f"  [{time.time() - t0:.0f}s]", flush=True)
                next_report += report_every
            stages = [k1]
            for c in (0.5, 0.5, 1.0):
                kp = stages[-1]
                x = fx + c * dtau * kp[0]
                y = fy + c * dtau * kp[1]
                p = fphi + c * dtau * kp[2]
                self.project_B(x, y)
                stages.append(self.rates(x, y, p))
            w = (1.0, 2.0, 2.0, 1.0)
            fx = fx + dtau / 6.0 * sum(wi * st[0] for wi, st in zip(w, stages))
            fy = fy + dtau / 6.0 * sum(wi * st[1] for wi, st in zip(w, stages))
            fphi = fphi + dtau / 6.0 * sum(wi * st[2] for wi, st in zip(w, stages))
            self.project_B(fx, fy)
            fx, fy, fphi = self.apply_cut(fx, fy, fphi)
            fx, fy, fphi = self.regrid(fx, fy, fphi)
            tau += dtau
            nstep += 1
        r = self.solve(fx, fy, fphi)
        return dict(fx=fx, fy=fy, fphi=fphi, r=r, tau=tau,
                    nstep=nstep, hist=hist, wall=time.time() - t0)


# ---------------------------------------------------------------------------
def summarize(solver, res):
    b = solver.beta
    sc, cp = solver.pressure(res["r"])
    sp = CubicSpline(sc, cp)
    sf = np.linspace(0.0, sc[-1], 20001)
    cf = sp(sf)
    i = int(np.argmax(cf))
    # force: trapezoid on the nodal values (C_p is smooth between nodes)
    force = math.cos(b) * np.trapz(cp, sc)
    # spray root: free-surface point of largest curvature, away from the cut
    # end of the jet; jet thickness measured 2 cut windows below the cut
    fx, fy = res["fx"], res["fy"]
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(fx), np.diff(fy)))])
    sb_ = s[-1] - s                                   # arc length from B
    spx, spy = CubicSpline(s, fx), CubicSpline(s, fy)
    curv = np.abs(spx(s, 1) * spy(s, 2) - spy(s, 1) * spx(s, 2))
    _, dfs = solver.face_coord(fx, fy)
    m = (sb_ > 3.0 * solver.cut_win) & (dfs < solver.cut_dist)
    j = np.nonzero(m)[0][np.argmax(curv[m])]
    sroot, droot = solver.face_coord(fx[j], fy[j])
    sB, _ = solver.face_coord(fx[-1], fy[-1])
    dcut = float(np.interp(2.0 * solver.cut_win, sb_[::-1], dfs[::-1]))
    out = dict(cpmax=cf[i], s_peak=sf[i], z_peak=-1.0 + sf[i] * math.sin(b),
               force=force, s_root=sroot, z_root=-1.0 + sroot * math.sin(b),
               d_root=droot, s_cut=sB, z_cut=-1.0 + sB * math.sin(b),
               d_cut=dcut, nbody=len(sc),
               nfs=len(fx))
    return out, sc, cp


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--beta", type=float, default=30.0,
                    help="deadrise angle in degrees")
    ap.add_argument("--res", type=float, default=1.0,
                    help="resolution factor; panel sizes scale as 1/res")
    ap.add_argument("--ds0", type=float, default=0.01,
                    help="panel size at the intersection (res=1)")
    ap.add_argument("--eps", type=float, default=0.06,
                    help="panel growth rate away from the intersection (res=1)")
    ap.add_argument("--dsbody", type=float, default=0.05,
                    help="largest body panel (res=1)")
    ap.add_argument("--narc", type=int, default=24,
                    help="panels on the far-field arc (res=1)")
    ap.add_argument("--R", type=float, default=100.0,
                    help="far-field radius in units of V t")
    ap.add_argument("--cut-angle", type=float, default=5.0,
                    help="jet cut: angle (deg) between surface and face")
    ap.add_argument("--cut-win", type=float, default=0.05,
                    help="jet cut: the angle is averaged over +- this arc "
                         "length")
    ap.add_argument("--cut-thick", type=float, default=0.5,
                    help="jet cut: also cut where the jet is thinner than "
                         "this many B-end panels")
    ap.add_argument("--cut-dist", type=float, default=0.25,
                    help="jet region: within this distance of the face")
    ap.add_argument("--fine-margin", type=float, default=0.3,
                    help="finest panels extend this far beyond the jet "
                         "region (on surface and face)")
    ap.add_argument("--tau-end", type=float, default=5.0,
                    help="pseudo-time ln t to march to")
    ap.add_argument("--cfl", type=float, default=0.25,
                    help="step = cfl / (largest strain rate of node motion)")
    ap.add_argument("--dtau-max", type=float, default=0.05)
    ap.add_argument("--out", default=None, help="CSV file to write")
    ap.add_argument("--rows", type=int, default=300)
    ap.add_argument("--quiet", action="store_true")
    a = ap.parse_args(argv)

    solver = WedgeBEM(a.beta, R=a.R, ds0=a.ds0 / a.res, eps=a.eps / a.res,
                      dsbody=a.dsbody / a.res,
                      narc=max(8, int(round(a.narc * a.res))),
                      cut_angle=a.cut_angle, cut_win=a.cut_win,
                      cut_thick=a.cut_thick * a.ds0 / a.res,
                      cut_dist=a.cut_dist, fine_margin=a.fine_margin)
    res = solver.march(a.tau_end, cfl=a.cfl, dtau_max=a.dtau_max,
                       verbose=not a.quiet)
    out, sc, cp = summarize(solver, res)
    print(f"beta={a.beta:g} res={a.res:g} R={a.R:g} cut_angle={a.cut_angle:g}"
          f" cut_win={a.cut_win:g}"
          f" tau_end={res['tau']:.2f} steps={res['nstep']} "
          f"wall={res['wall']:.1f}s nbody={out['nbody']} nfs={out['nfs']}")
    print(f"peak Cp          = {out['cpmax']:.4f}")
    print(f"peak at s/(Vt)   = {out['s_peak']:.4f}   z/(Vt) = {out['z_peak']:.4f}")
    print(f"F/(rho V^3 t)    = {out['force']:.4f}")
    print(f"spray root (max FS curvature): s/(Vt) = {out['s_root']:.4f}  "
          f"z/(Vt) = {out['z_root']:.4f}  distance from face {out['d_root']:.4f}")
    print(f"jet cut / B:     s/(Vt) = {out['s_cut']:.4f}  z/(Vt) = "
          f"{out['z_cut']:.4f}  jet thickness at cut {out['d_cut']:.4f}")
    if a.out:
        sp = CubicSpline(sc, cp)
        s = np.linspace(0.0, sc[-1], a.rows)
        z = -1.0 + s * math.sin(solver.beta)
        np.savetxt(a.out, np.column_stack([s, z, sp(s)]), delimiter=",",
                   header="s_over_Vt,z_over_Vt,cp", comments="", fmt="%.6f")
        print(f"wrote {a.out}")
    return out


if __name__ == "__main__":
    main()
