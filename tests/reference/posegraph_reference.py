#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
"""Independent reference for the chi-square minimum of framework/backend (docs/pose-graph.md).

Written from g2o's definitions only, sharing no code with the C++ and not using Ceres:
  chi2 = sum over edges of e^T Omega e,
  EDGE_SE2:      e = t2v(Z^-1 (Xi^-1 Xj)), the angle wrapped to (-pi, pi];
  EDGE_SE3:QUAT: e = [t; q_xyz] of Z^-1 (Xi^-1 Xj), the quaternion's sign chosen so that w >= 0;
  Omega read upper-triangular row by row.
Poses are kept as (x, y, theta) in SE(2) and as (t, R) with R a 3x3 rotation matrix in SE(3)
(updated R <- R expm(hat(w)), a right perturbation), unlike the C++ (Ceres, unit quaternions).
The Jacobian is by central differences, evaluated for all edges at once; the minimizer is a
damped Gauss-Newton (Levenberg-Marquardt with Marquardt's diagonal scaling and Nielsen's damping
update) solving each step with scipy.sparse (SuperLU). The vertex with the smallest id is held
fixed, as the C++ does by default. The start is the file's vertices.

Usage: posegraph_reference.py [--tolerance T] [--max-iterations N] FILE.g2o [FILE.g2o ...]

Output, per file, one "name.key value" line each, floats in repr() (round-trippable) form:
  nodes, edges, initial_chi2, final_chi2, iterations, termination.
Needs numpy and scipy, which on Debian load only in /usr/bin/python3.
"""
import argparse
import os
import sys

import numpy as np
import scipy.sparse
import scipy.sparse.linalg


def read_g2o(path):
    vertices, edges = {}, []
    with open(path) as f:
        for raw in f:
            fields = raw.split()
            if not fields:
                continue
            tag, values = fields[0], fields[1:]
            if tag == "VERTEX_SE2":
                vertices[int(values[0])] = np.array([float(v) for v in values[1:4]])
            elif tag == "VERTEX_SE3:QUAT":
                vertices[int(values[0])] = np.array([float(v) for v in values[1:8]])
            elif tag in ("EDGE_SE2", "EDGE_SE3:QUAT"):
                dim = 3 if tag == "EDGE_SE2" else 6
                n_meas = 3 if tag == "EDGE_SE2" else 7
                meas = np.array([float(v) for v in values[2:2 + n_meas]])
                upper = [float(v) for v in values[2 + n_meas:]]
                info = np.zeros((dim, dim))
                k = 0
                for r in range(dim):
                    for c in range(r, dim):
                        info[r, c] = info[c, r] = upper[k]
                        k += 1
                edges.append((int(values[0]), int(values[1]), meas, info))
            else:
                raise ValueError("%s: unsupported tag %s" % (path, tag))
    return vertices, edges


def wrap(a):
    w = np.remainder(a + np.pi, 2.0 * np.pi) - np.pi  # [-pi, pi)
    return np.where(w == -np.pi, np.pi, w)


def quat_to_matrix(q):
    """q: (..., 4) as x, y, z, w (normalized here) -> (..., 3, 3)."""
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    x, y, z, w = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
    ], -2)


def matrix_to_quat_xyz(R):
    """(..., 3, 3) -> the x, y, z of the unit quaternion with w >= 0 (Shepperd's method)."""
    tr = np.trace(R, axis1=-2, axis2=-1)
    cand = np.stack([tr, R[..., 0, 0], R[..., 1, 1], R[..., 2, 2]], -1)
    pick = np.argmax(cand, axis=-1)
    q = np.zeros(R.shape[:-2] + (4,))  # w, x, y, z
    m = pick == 0
    s = np.sqrt(1.0 + tr[m]) * 2
    q[m] = np.stack([0.25 * s, (R[m, 2, 1] - R[m, 1, 2]) / s, (R[m, 0, 2] - R[m, 2, 0]) / s,
                     (R[m, 1, 0] - R[m, 0, 1]) / s], -1)
    for i, j, k, col in ((0, 1, 2, 1), (1, 2, 0, 2), (2, 0, 1, 3)):
        m = pick == col
        s = np.sqrt(1.0 + R[m, i, i] - R[m, j, j] - R[m, k, k]) * 2
        v = np.zeros((int(m.sum()), 4))
        v[:, 0] = (R[m, k, j] - R[m, j, k]) / s
        v[:, 1 + i] = 0.25 * s
        v[:, 1 + j] = (R[m, j, i] + R[m, i, j]) / s
        v[:, 1 + k] = (R[m, k, i] + R[m, i, k]) / s
        q[m] = v
    q = np.where(q[..., :1] < 0, -q, q)
    return q[..., 1:]


def expm_so3(w):
    """(..., 3) rotation vectors -> (..., 3, 3) by Rodrigues."""
    theta = np.linalg.norm(w, axis=-1)
    K = np.zeros(w.shape[:-1] + (3, 3))
    K[..., 0, 1], K[..., 0, 2], K[..., 1, 2] = -w[..., 2], w[..., 1], -w[..., 0]
    K[..., 1, 0], K[..., 2, 0], K[..., 2, 1] = w[..., 2], -w[..., 1], w[..., 0]
    small = theta < 1e-8
    safe = np.where(small, 1.0, theta)
    a = np.where(small, 1.0 - theta**2 / 6, np.sin(safe) / safe)
    b = np.where(small, 0.5 - theta**2 / 24, (1 - np.cos(safe)) / safe**2)
    return np.eye(3) + a[..., None, None] * K + b[..., None, None] * (K @ K)


class Se2:
    dof, err = 3, 3

    def __init__(self, vertices):
        self.ids = sorted(vertices)
        self.x = np.array([vertices[i] for i in self.ids])

    def errors(self, xi, xj, meas):
        c, s = np.cos(xi[:, 2]), np.sin(xi[:, 2])
        dx, dy = xj[:, 0] - xi[:, 0], xj[:, 1] - xi[:, 1]
        ux, uy = c * dx + s * dy - meas[:, 0], -s * dx + c * dy - meas[:, 1]
        cz, sz = np.cos(meas[:, 2]), np.sin(meas[:, 2])
        return np.stack([cz * ux + sz * uy, -sz * ux + cz * uy,
                         wrap(xj[:, 2] - xi[:, 2] - meas[:, 2])], -1)

    def state(self):
        return self.x

    def perturbed(self, x, delta):
        return x + delta

    def retract(self, delta):
        self.x = self.x + delta
        self.x[:, 2] = wrap(self.x[:, 2])


class Se3:
    dof, err = 6, 6

    def __init__(self, vertices):
        self.ids = sorted(vertices)
        v = np.array([vertices[i] for i in self.ids])
        self.t, self.R = v[:, :3], quat_to_matrix(v[:, 3:])

    def errors(self, xi, xj, meas):
        ti, Ri = xi
        tj, Rj = xj
        tz, Rz = meas
        Ri_t = np.swapaxes(Ri, -1, -2)
        Rz_t = np.swapaxes(Rz, -1, -2)
        t_ij = np.einsum("nab,nb->na", Ri_t, tj - ti)
        R_ij = Ri_t @ Rj
        t_d = np.einsum("nab,nb->na", Rz_t, t_ij - tz)
        R_d = Rz_t @ R_ij
        return np.concatenate([t_d, matrix_to_quat_xyz(R_d)], -1)

    def state(self):
        return (self.t, self.R)

    def perturbed(self, x, delta):
        t, R = x
        return (t + delta[:, :3], R @ expm_so3(delta[:, 3:]))

    def retract(self, delta):
        self.t, self.R = self.perturbed((self.t, self.R), delta)


def take(x, idx):
    return tuple(a[idx] for a in x) if isinstance(x, tuple) else x[idx]


def solve(path, tolerance, max_iterations):
    vertices, edges = read_g2o(path)
    if not vertices:
        raise ValueError("%s: no vertices (the reference starts from the file's vertices)" % path)
    se3 = len(next(iter(vertices.values()))) == 7
    model = Se3(vertices) if se3 else Se2(vertices)
    index = {v: k for k, v in enumerate(model.ids)}
    ii = np.array([index[e[0]] for e in edges])
    jj = np.array([index[e[1]] for e in edges])
    meas = np.array([e[2] for e in edges])
    if se3:
        meas = (meas[:, :3], quat_to_matrix(meas[:, 3:]))
    # r = L^T e with Omega = L L^T, so |r|^2 = e^T Omega e.
    sqrt_info = np.array([np.linalg.cholesky(e[3]).T for e in edges])
    n, m, d, ne = len(model.ids), len(edges), model.dof, model.err

    def residuals(x):
        e = model.errors(take(x, ii), take(x, jj), meas)
        return np.einsum("nab,nb->na", sqrt_info, e).ravel()

    def jacobian(x):
        rows, cols, vals = [], [], []
        h = 1e-6
        base_i, base_j = take(x, ii), take(x, jj)
        row_idx = (np.arange(m) * ne)[:, None] + np.arange(ne)[None, :]
        for side, nodes in ((0, ii), (1, jj)):
            for k in range(d):
                delta = np.zeros((m, d))
                delta[:, k] = h
                plus = [base_i, base_j]
                minus = [base_i, base_j]
                plus[side] = model.perturbed(plus[side], delta)
                minus[side] = model.perturbed(minus[side], -delta)
                ep = model.errors(plus[0], plus[1], meas)
                em = model.errors(minus[0], minus[1], meas)
                diff = (ep - em)
                if not se3:
                    diff[:, 2] = wrap(diff[:, 2])
                col = np.einsum("nab,nb->na", sqrt_info, diff / (2 * h))
                rows.append(row_idx.ravel())
                cols.append(np.repeat(nodes * d + k, ne))
                vals.append(col.ravel())
        J = scipy.sparse.coo_matrix(
            (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
            shape=(m * ne, n * d)).tocsc()
        return J[:, d:]  # the first vertex (smallest id) is the fixed gauge

    r = residuals(model.state())
    initial_chi2 = float(r @ r)
    chi2 = initial_chi2
    lam, nu = 1e-4, 2.0
    termination = "max_iterations"
    iterations = 0
    J = jacobian(model.state())
    while iterations < max_iterations:
        iterations += 1
        g = J.T @ r
        if np.max(np.abs(g)) <= tolerance:
            termination = "gradient_tolerance"
            break
        H = (J.T @ J).tocsc()
        diag = np.clip(H.diagonal(), 1e-6, 1e32)
        A = (H + scipy.sparse.diags(lam * diag)).tocsc()
        step = scipy.sparse.linalg.spsolve(A, -g)
        full = np.zeros((n, d))
        full[1:] = step.reshape(n - 1, d)
        old_state = model.state()
        trial = model.perturbed(old_state, full)
        r_new = residuals(trial)
        chi2_new = float(r_new @ r_new)
        predicted = -(2 * g @ step + step @ (H @ step))  # decrease of |r|^2 by the linear model
        rho = (chi2 - chi2_new) / predicted if predicted > 0 else -1.0
        if rho > 0:
            if se3:
                model.t, model.R = trial
            else:
                trial[:, 2] = wrap(trial[:, 2])
                model.x = trial
            decrease = chi2 - chi2_new
            chi2, r = chi2_new, r_new
            lam *= max(1.0 / 3.0, 1.0 - (2.0 * rho - 1.0) ** 3)
            nu = 2.0
            if decrease <= tolerance * chi2:
                termination = "function_tolerance"
                break
            state_norm = np.linalg.norm(model.t if se3 else model.x)
            if np.linalg.norm(step) <= tolerance * (state_norm + tolerance):
                termination = "parameter_tolerance"
                break
            J = jacobian(model.state())
        else:
            lam *= nu
            nu *= 2.0
            if lam > 1e32:
                termination = "damping_limit"
                break
    return {"nodes": n, "edges": m, "initial_chi2": initial_chi2, "final_chi2": chi2,
            "iterations": iterations, "termination": termination}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--tolerance", type=float, default=1e-12)
    parser.add_argument("--max-iterations", type=int, default=1000)
    parser.add_argument("files", nargs="+")
    args = parser.parse_args()
    for path in args.files:
        name = os.path.splitext(os.path.basename(path))[0]
        result = solve(path, args.tolerance, args.max_iterations)
        for key, value in result.items():
            print("%s.%s %s" % (name, key, repr(value) if isinstance(value, float) else value))
        sys.stdout.flush()


if __name__ == "__main__":
    main()
