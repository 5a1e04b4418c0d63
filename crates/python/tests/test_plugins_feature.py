"""Plugins reach `import pipedyn`: the module built with the example plugins linked in.

Runs only when the native module was built with the cargo feature
``example-plugins`` (docs/plugins.md)::

    MATURIN_PEP517_ARGS="--features example-plugins" \\
        pip install --no-build-isolation --force-reinstall --no-deps ./crates/python
    PIPEDYN_EXPECT_PLUGINS=1 python -m pytest -q crates/python/tests/test_plugins_feature.py

and is skipped otherwise, unless ``PIPEDYN_EXPECT_PLUGINS=1`` is set (CI
sets it after the feature build, so that a module that lost its plugins
fails instead of skipping). One check per plugin kind of examples/plugins,
each computed from Python through a case TOML text that names the plugin,
against an independent closed form (the same ones as
examples/plugins/tests/plugin_binary.rs):

- boundary model ``rotational-compliance``: the eigenvalues of a
  pinned–compliant beam, −2μ sin μ + λ(cos μ − sin μ coth μ) = 0, λ = 1/c;
- slip model ``constant-slip``: α = ε_g/(ε_g + k(1 − ε_g)), and the divergence
  of a horizontal pinned–pinned pipe, Γ_l² (1 + k² M_g/M_l) = π²;
- term ``pasternak-foundation``: the divergence of a pinned–pinned pipe of
  single-phase liquid on a Pasternak foundation,
  Γ_cr² = min_n [n²π² + k*/(n²π²) + g*] (docs/model.md §13).
"""

import math
import os

import pytest

import pipedyn


def _names(entries):
    return {e.name for e in entries}


def _terms():
    """The registered terms (``pipedyn.plugins().terms``)."""
    return pipedyn.plugins().terms


BUILT_WITH_PLUGINS = "rotational-compliance" in _names(pipedyn.plugins()["boundary"])
EXPECTED = os.environ.get("PIPEDYN_EXPECT_PLUGINS") == "1"

pytestmark = pytest.mark.skipif(
    not (BUILT_WITH_PLUGINS or EXPECTED),
    reason="the native module was built without --features example-plugins",
)

# The paper's pipe (Table 3), horizontal (g = 0).
PIPE = """
[pipe]
ei = 0.003
length = 0.547
mass_per_length = 0.0657
inner_diameter = 0.00925
gravity = 0.0
"""


def case(fluid, bottom, modes, terms=""):
    return pipedyn.Case.from_toml(
        PIPE
        + "\n[fluid]\nrho_gas = 1.2\nrho_liquid = 1000.0\n"
        + fluid
        + '\n[boundary.top]\nmodel = "simply-supported"\n'
        + "\n[boundary.bottom]\n"
        + bottom
        + f"\n[solver]\nmodes = {modes}\n"
        + terms
    )


def bisect(f, a, b):
    fa = f(a)
    assert fa * f(b) < 0.0, (a, b)
    for _ in range(200):
        m = 0.5 * (a + b)
        if (f(m) > 0.0) == (fa > 0.0):
            a = m
        else:
            b = m
    return 0.5 * (a + b)


def test_the_module_lists_all_three_example_plugins():
    listed = pipedyn.plugins()
    assert {"rotational-compliance", "clamped"} <= _names(listed["boundary"])
    assert {"constant-slip", "homogeneous"} <= _names(listed["slip"])
    assert {"pasternak-foundation", "elastic-foundation"} <= _names(_terms())


def test_boundary_plugin_rotational_compliance_eigenvalues():
    # Pinned at x = 0, compliance c = 0.5 (λ = 2) at x = 1:
    # X = a sin μx + b sinh μx gives −2μ sin μ + λ (cos μ − sin μ coth μ) = 0.
    c = 0.5
    pipe = case(
        'eps_g = 0.5\nslip = "homogeneous"\n',
        f'model = "rotational-compliance"\nc = {c}\n',
        modes=8,
    )
    mu = pipe.modes().mu
    lam = 1.0 / c

    def f(m):
        return -2.0 * m * math.sin(m) + lam * (math.cos(m) - math.sin(m) / math.tanh(m))

    assert len(mu) == 8
    for i, m in enumerate(mu):
        n = i + 1
        exact = bisect(f, n * math.pi + 1e-9, (n + 0.5) * math.pi - 1e-9)
        assert abs(m - exact) < 1e-12, (n, m, exact)
    assert pipe.summary()["bottom"] == "rotational-compliance (c = 0.5)"

    # A bad parameter is a ValueError naming the key.
    with pytest.raises(ValueError, match=r"boundary\.bottom\.c = -1 is out of range"):
        pipe.with_(**{"boundary.bottom.c": -1})


def test_slip_plugin_constant_slip_void_fraction_and_divergence():
    # Constant K = 2 at ε_g = 0.5: α = ε/(ε + K(1 − ε)) = 1/3. With g = 0 and
    # pinned–pinned ends the divergence is V² = Γ_l² + Γ_g² = π², where
    # Γ_g/Γ_l = K sqrt(M_g/M_l), M_l = ρ_l A (1 − α), M_g = ρ_g A α
    # (docs/model.md §4); the sine modes make it exact at any N_W.
    eps, k = 0.5, 2.0
    pipe = case(
        f'eps_g = {eps}\nslip = "constant-slip"\nslip_params = {{ k = {k} }}\n',
        'model = "simply-supported"\n',
        modes=6,
    )
    s = pipe.summary()
    alpha = eps / (eps + k * (1.0 - eps))
    assert s["slip_ratio"] == k
    assert abs(s["void_fraction"] - alpha) < 1e-14
    ratio2 = k * k * (1.2 * alpha) / (1000.0 * (1.0 - alpha))
    expected = math.pi / math.sqrt(1.0 + ratio2)
    got = pipe.critical().gamma_l
    assert abs(got - expected) < 1e-8, (got, expected)

    # k = 1 is homogeneous flow: the same frequencies, bit for bit.
    homogeneous = case(f'eps_g = {eps}\nslip = "homogeneous"\n', 'model = "simply-supported"\n', 6)
    one = pipe.with_(**{"fluid.slip_params.k": 1})
    assert list(one.frequencies(2.0).omega) == list(homogeneous.frequencies(2.0).omega)


@pytest.mark.parametrize("k_star, g_star, mode", [(100.0, 2.0, 1), (500.0, 10.0, 2)])
def test_term_plugin_pasternak_foundation_divergence(k_star, g_star, mode):
    # Single-phase liquid (ε_g = 0), g = 0 (γ = 0), pinned–pinned: in sin nπx
    # the static buckling of w'''' + (Γ² − g*) w'' + k* w = 0 is
    # Γ_cr² = min_n [n²π² + k*/(n²π²) + g*].
    terms = f'\n[[terms]]\nmodel = "pasternak-foundation"\nk_star = {k_star}\ng_star = {g_star}\n'
    pipe = case('eps_g = 0.0\nslip = "homogeneous"\n', 'model = "simply-supported"\n', 20, terms)

    def exact(n):
        q = (n * math.pi) ** 2
        return q + k_star / q + g_star

    best = min(range(1, 7), key=exact)
    assert best == mode
    g = pipe.critical().gamma_l
    assert abs(g * g - exact(best)) < 1e-6, (g * g, exact(best))
