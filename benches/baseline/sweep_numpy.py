#!/usr/bin/env python3
"""The sweep of `pipedyn sweep` written in plain NumPy, as a peer script would be.

An independent implementation of docs/model.md §2–§8 for the paper's case
(Fu et al. 2025, Table 3: ε_g = 0.5, r1 = r2 = 0.5, N_W = 10) that shares no
code with pipedyn:

- dimensionless groups from the SI data of Table 3 and the Monette–Pettigrew
  slip ratio (§2, §4);
- beam eigenvalues μ_i as roots of det B(μ) in the exponential basis (§5),
  found by a scan and bisection, eigenfunctions as null vectors of B(μ_i),
  normalized on the quadrature grid;
- the GITT matrices A, B, G by composite Gauss–Legendre quadrature (§6);
- at each Γ_l: K and C, the companion matrix [[0, I], [−K, −C]], all its
  eigenvalues with numpy.linalg.eigvals, ω = −iλ (§7), and the paper's slot
  classification into mode orders (§8: growing root of each ±iσ pair, S
  singles on the real axis, F/f conjugate pairs), reported like
  `sweep --json` (Stable: Im ω := 0, Divergent: Re ω := 0).

`sweep(gamma_l)` loops over Γ_l the way a peer script does (one eigvals per
point); `sweep_batched(gamma_l)` hands NumPy the whole stack of companion
matrices in one eigvals call (the fastest plain-NumPy form). Both return a
complex array of shape (len(gamma_l), orders). Run as a script it prints the
first rows of the paper's sweep.
"""

import math

import numpy as np

# Table 3 of the paper (fixtures/fu2025.toml), SI units.
EI, LENGTH, M_PIPE, DIAMETER = 0.003, 0.547, 0.0657, 0.00925
RHO_GAS, RHO_LIQUID, G = 1.2, 1000.0, 9.81
EPS_G, R_TOP, R_BOTTOM, N_W = 0.5, 0.5, 0.5, 10

# The paper's classification tolerance, relative to the largest |ω|
# (pipedyn_stability::CLASSIFY_RTOL; docs/model.md §10.4).
CLASSIFY_RTOL = 1e-6


def groups(eps_g=EPS_G):
    """β_l, β_g, γ and Γ_g/Γ_l of docs/model.md §2 and §4 (Monette–Pettigrew slip)."""
    area = math.pi * DIAMETER**2 / 4
    k = math.sqrt(eps_g / (1 - eps_g))
    alpha = eps_g / (eps_g + k * (1 - eps_g))
    m_l, m_g = RHO_LIQUID * area * (1 - alpha), RHO_GAS * area * alpha
    total = m_l + m_g + M_PIPE
    return {
        "beta_l": m_l / total,
        "beta_g": m_g / total,
        "gamma": G * LENGTH**3 * total / EI,
        "gas_per_liquid": k * math.sqrt(RHO_GAS * alpha / (RHO_LIQUID * (1 - alpha))),
    }


def _basis(mu, x):
    """sin μx, cos μx, e^(−μx), e^(−μ(1−x)) and their derivatives / μ^k (k = 0, 1, 2)."""
    s, c = np.sin(mu * x), np.cos(mu * x)
    e0, e1 = np.exp(-mu * x), np.exp(-mu * (1 - x))
    d0 = np.stack([s, c, e0, e1])
    d1 = np.stack([c, -s, -e0, e1])
    d2 = np.stack([-s, -c, e0, e1])
    return d0, d1, d2


def _end_matrix(mu, r_top=R_TOP, r_bottom=R_BOTTOM):
    """B(μ): w = 0 and (1 − r) X'' ∓ 3r X' = 0 at x = 0 / x = 1 (§3), rows scaled by 1/μ.

    μ may be an array: the result is then a stack of 4 × 4 matrices.
    """
    mu = np.asarray(mu, dtype=float)
    rows = []
    for x, r, sign in ((0.0, r_top, -1.0), (1.0, r_bottom, 1.0)):
        d0, d1, d2 = _basis(mu, x)
        rows.append(d0)
        # X'' = μ² d2, X' = μ d1: (1 − r) μ² d2 + sign·3r μ d1, divided by μ.
        rows.append((1 - r) * mu * d2 + sign * 3 * r * d1)
    return np.moveaxis(np.array(rows), (0, 1), (-2, -1))


def beam_modes(n=N_W, step=1e-2):
    """The first n roots μ_i of det B(μ) and the null vectors a_i (§5)."""
    grid = np.arange(1.0, (n + 1) * math.pi + 1.0, step)
    det = np.linalg.det(_end_matrix(grid))
    idx = np.nonzero(np.sign(det[:-1]) * np.sign(det[1:]) < 0)[0][:n]
    if len(idx) != n:
        raise RuntimeError(f"found {len(idx)} of {n} beam eigenvalues")
    # Bisection of every bracket at once, to rounding.
    lo, hi, flo = grid[idx], grid[idx + 1], det[idx]
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        fm = np.linalg.det(_end_matrix(mid))
        left = np.sign(fm) == np.sign(flo)
        lo, flo = np.where(left, mid, lo), np.where(left, fm, flo)
        hi = np.where(left, hi, mid)
    roots = 0.5 * (lo + hi)
    vecs = np.linalg.svd(_end_matrix(roots))[2][:, -1, :]
    return roots, vecs


def gauss_grid(panels=64, nodes=16):
    """Composite Gauss–Legendre nodes and weights on (0, 1)."""
    t, w = np.polynomial.legendre.leggauss(nodes)
    edges = np.linspace(0.0, 1.0, panels + 1)
    a, b = edges[:-1, None], edges[1:, None]
    x = (0.5 * (b - a) * t + 0.5 * (a + b)).ravel()
    wx = (0.5 * (b - a) * w).ravel()
    return x, wx


def gitt_matrices(n=N_W):
    """μ_i and the GITT matrices A, B, G of docs/model.md §6."""
    mu, vecs = beam_modes(n)
    x, wx = gauss_grid()
    X, X1, X2 = [], [], []
    for m, a in zip(mu, vecs):
        d0, d1, d2 = _basis(m, x)
        f = a @ d0
        norm = math.sqrt(np.sum(wx * f * f))
        X.append(f / norm)
        X1.append(m * (a @ d1) / norm)
        X2.append(m * m * (a @ d2) / norm)
    X, X1, X2 = np.array(X), np.array(X1), np.array(X2)
    A = (X * wx) @ X2.T
    B = (X * wx * (x - 1)) @ X2.T
    Gm = (X * wx) @ X1.T
    return mu, A, B, Gm


class Model:
    """K(Γ_l) and C(Γ_l) of the paper's case: K = diag μ⁴ + ΣΓ² A + γ (B + G), C = 2 ΣΓ√β G."""

    def __init__(self, eps_g=EPS_G, n=N_W):
        g = groups(eps_g)
        self.groups = g
        self.mu, A, B, Gm = gitt_matrices(n)
        self.n = n
        self.k0 = np.diag(self.mu**4) + g["gamma"] * (B + Gm)
        self.a = A
        self.g = Gm
        self.centrifugal = 1 + g["gas_per_liquid"] ** 2  # Σ Γ_k² / Γ_l²
        self.coriolis = 2 * (math.sqrt(g["beta_l"]) + g["gas_per_liquid"] * math.sqrt(g["beta_g"]))

    def companion(self, gamma_l):
        """[[0, I], [−K, −C]] at Γ_l (w̄ = a e^(λτ), ω = −iλ)."""
        n = self.n
        k = self.k0 + self.centrifugal * gamma_l**2 * self.a
        c = self.coriolis * gamma_l * self.g
        comp = np.zeros((2 * n, 2 * n))
        comp[:n, n:] = np.eye(n)
        comp[n:, :n] = -k
        comp[n:, n:] = -c
        return comp


def orders(omega, k):
    """The lowest k orders of a spectrum, as `sweep --json` reports them (§8)."""
    scale = max(1.0, float(np.max(np.abs(omega))))
    tol = CLASSIFY_RTOL * scale
    out = []
    axis = np.sort(omega.imag[np.abs(omega.real) <= tol])
    for im in axis[: (len(axis) + 1) // 2]:
        out.append(complex(0.0, min(im, 0.0)))  # D: the growing root, Re ω := 0
    units = []
    right = sorted((w for w in omega if w.real > tol), key=lambda w: (w.real, w.imag))
    flutter = []
    for w in right:
        if abs(w.imag) <= tol:
            units.append((w.real, [complex(w.real, 0.0)]))  # S: Im ω := 0
        else:
            flutter.append(w)
    while flutter:
        first = flutter.pop(0)
        if not flutter:
            units.append((first.real, [first]))
            break
        j = min(range(len(flutter)), key=lambda i: math.hypot(flutter[i].real - first.real, flutter[i].imag + first.imag))
        p = flutter.pop(j)
        lo, hi = (first, p) if first.imag <= p.imag else (p, first)
        units.append((0.5 * (lo.real + hi.real), [lo, hi]))  # F, then f
    units.sort(key=lambda u: u[0])
    for _, ws in units:
        out.extend(ws)
    row = np.full(k, complex(np.nan, np.nan))
    row[: min(k, len(out))] = out[:k]
    return row


def sweep(gamma_l, k=4, model=None):
    """ω of the lowest k orders at each Γ_l, one eigvals call per point (a peer script's loop)."""
    model = model or Model()
    out = np.empty((len(gamma_l), k), dtype=complex)
    for i, g in enumerate(gamma_l):
        lam = np.linalg.eigvals(model.companion(g))
        out[i] = orders(-1j * lam, k)
    return out


def sweep_batched(gamma_l, k=4, model=None):
    """The same sweep with every companion matrix in one batched eigvals call."""
    model = model or Model()
    comps = np.stack([model.companion(g) for g in gamma_l])
    lam = np.linalg.eigvals(comps)
    return np.array([orders(-1j * row, k) for row in lam])


if __name__ == "__main__":
    m = Model()
    print("groups:", m.groups)
    print("mu:", m.mu[:4])
    np.set_printoptions(precision=6, suppress=True)
    print(sweep(np.linspace(0, 15, 6), model=m))
