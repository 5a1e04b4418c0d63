"""Issue 24, classes 9 and 10 through Python: the facade's checks and
values reach Python as they reach the command line (crates/cli/tests/hostile/
outputs_values.rs is the CLI side)."""

import math

import pytest

import pipedyn

DIMENSIONLESS = """dimensionless = { beta = 0.2, gamma = 10, beta_g = 0.01, gas_velocity_ratio = 0.1 }

[boundary.top]
model = "clamped"

[boundary.bottom]
model = "free"
"""

DRIFT = {
    "fluid.slip": "drift-flux",
    "fluid.slip_params.closure": "woldesemayat-ghajar",
    "solver.modes": 4,
}


def test_compare_slip_refuses_a_dimensionless_case():
    # Class 9: exit 0 with 152 failed points before; the facade refuses it.
    case = pipedyn.Case.from_toml(DIMENSIONLESS)
    with pytest.raises(ValueError, match=r"\[dimensionless\]"):
        case.compare_slip([0.1, 0.5])


def test_velocity_dependent_groups_are_given_or_explained():
    # Class 10: K, beta_l, gamma were NaN (JSON null) without a word.
    rated = pipedyn.Case.paper().with_(
        **DRIFT, **{"fluid.mass_flow_gas": 0.001, "fluid.mass_flow_liquid": 1.0}
    )
    s = rated.summary()
    for key in ["slip_ratio", "void_fraction", "beta_l", "beta_g", "gamma"]:
        assert isinstance(s[key], float) and math.isfinite(s[key]), (key, s[key])
    assert "rated operating point" in s["groups_note"]
    free = pipedyn.Case.paper().with_(**DRIFT).summary()
    assert free["gamma"] is None and free["slip_ratio"] is None
    assert "fixes no operating point" in free["groups_note"]
    # A constant slip model: fixed groups and no note.
    paper = pipedyn.Case.paper().summary()
    assert "groups_note" not in paper and paper["slip_ratio"] == 1.0


def test_dimensionless_void_fraction_is_none_with_a_reason():
    s = pipedyn.Case.from_toml(DIMENSIONLESS).summary()
    assert s["void_fraction"] is None
    assert "void fraction" in s["groups_note"]


def test_overflowing_gamma_and_a_flow_without_liquid_name_the_key_set():
    # Class 11: the generic "system matrices are not finite", and fluid.eps_g.
    with pytest.raises(ValueError, match=r"^pipe\.ei = 2\.2e-308 is out of range"):
        pipedyn.Case.paper().with_(**{"pipe.ei": 2.2e-308}).critical()
    with pytest.raises(ValueError, match=r"^fluid\.mass_flow_gas = 1e300 is out of range"):
        pipedyn.Case.paper().with_(
            **{"fluid.mass_flow_gas": 1e300, "fluid.mass_flow_liquid": 1.0}
        ).critical()
