//! Bad input is a typed error naming the case, never a panic; parts this
//! formulation cannot represent exactly are refused by name.

mod common;

use common::{Support, lowest, spring};
use pipedyn_collocation::{CollocationError, CollocationModel, DEFAULT_POINTS};
use pipedyn_eigen::{Clamped, Free, SimplySupported};
use pipedyn_flow::TwoPhaseState;
use pipedyn_transform::{
    Block, Coefficient, End, EndPart, EndRelation, GittOperators, PointPart, StrongForm, Target,
    Term, TransformError,
};
use std::sync::Arc;

fn still() -> TwoPhaseState {
    TwoPhaseState::dimensionless(0.0, 0.0, 0.0, 0.0).unwrap()
}

fn build(
    top: &dyn pipedyn_eigen::BoundaryCondition,
    bottom: &dyn pipedyn_eigen::BoundaryCondition,
    terms: Vec<Arc<dyn Term>>,
) -> Result<CollocationModel, CollocationError> {
    CollocationModel::with_terms(top, bottom, DEFAULT_POINTS, still(), &terms)
}

#[test]
fn points_outside_the_pipe_are_refused() {
    for x0 in [0.0, 1.0, -0.1, 1.5, f64::NAN, f64::INFINITY] {
        let err = build(
            &SimplySupported,
            &SimplySupported,
            vec![Arc::new(spring(x0, 1.0))],
        )
        .unwrap_err();
        assert!(
            matches!(&err, CollocationError::PointOutside { term, .. } if term == "test-point-spring"),
            "{err:?}"
        );
        assert!(
            err.to_string()
                .contains("strictly inside the pipe, in (0, 1)"),
            "{err}"
        );
        let err = build(
            &SimplySupported,
            &SimplySupported,
            vec![Arc::new(Support(x0))],
        )
        .unwrap_err();
        assert!(
            matches!(err, CollocationError::PointOutside { .. }),
            "{err:?}"
        );
    }
}

#[test]
fn two_supports_at_one_point_are_refused() {
    let err = build(
        &SimplySupported,
        &SimplySupported,
        vec![Arc::new(Support(0.3)), Arc::new(Support(0.3))],
    )
    .unwrap_err();
    assert!(
        matches!(err, CollocationError::DuplicateConstraint { .. }),
        "{err:?}"
    );
    assert!(
        err.to_string()
            .starts_with("two point supports at x0 = 0.3"),
        "{err}"
    );
}

#[test]
fn points_out_of_range_are_refused() {
    for p in [0, 15, 97, 1000] {
        let err = CollocationModel::new(&Clamped, &Free, p, still()).unwrap_err();
        assert_eq!(
            err.to_string(),
            format!("solver.points = {p} is out of range: must be an integer in [16, 96]")
        );
    }
}

/// A term with one end part (and nothing else).
#[derive(Debug)]
struct EndTerm(EndPart);

impl Term for EndTerm {
    fn name(&self) -> &'static str {
        "test-end-part"
    }
    fn blocks(&self, _: &GittOperators) -> Result<Vec<Block>, TransformError> {
        Ok(Vec::new())
    }
    fn strong_form(&self) -> Option<StrongForm> {
        Some(StrongForm {
            ends: vec![self.0.clone()],
            ..StrongForm::default()
        })
    }
}

fn end_part(relation: EndRelation, target: Target, coefficient: Coefficient, m: usize) -> EndPart {
    EndPart {
        end: End::Bottom,
        relation,
        target,
        coefficient,
        factor: 0.3,
        derivative: m,
    }
}

/// A damping part on a free end's shear relation would make the pencil
/// first order there: refused by name, with the reason.
#[test]
fn first_order_relations_are_refused() {
    let t = EndTerm(end_part(
        EndRelation::Shear,
        Target::Damping,
        Coefficient::Constant,
        0,
    ));
    let err = build(&Clamped, &Free, vec![Arc::new(t)])
        .unwrap_err()
        .to_string();
    assert!(
        err.starts_with("the term `test-end-part` cannot be collocated: a damping part on the bottom end's shear relation"),
        "{err}"
    );
    #[derive(Debug)]
    struct Dashpot;
    impl Term for Dashpot {
        fn name(&self) -> &'static str {
            "test-point-dashpot"
        }
        fn blocks(&self, _: &GittOperators) -> Result<Vec<Block>, TransformError> {
            Ok(Vec::new())
        }
        fn strong_form(&self) -> Option<StrongForm> {
            Some(StrongForm {
                points: vec![PointPart {
                    x0: 0.4,
                    target: Target::Damping,
                    coefficient: Coefficient::Constant,
                    factor: 1.0,
                    derivative: 0,
                }],
                ..StrongForm::default()
            })
        }
    }
    let err = build(&SimplySupported, &SimplySupported, vec![Arc::new(Dashpot)])
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("`test-point-dashpot` cannot be collocated: a damping part at x0 = 0.4"),
        "{err}"
    );
}

/// A damping part on X'' of a free end's moment relation X'' = 0 (a
/// Kelvin–Voigt end part) leaves (1 + cλ) X'' = 0: the same finite roots,
/// so it is taken (dropped exactly).
#[test]
fn a_damping_part_on_a_zero_moment_is_exact_to_drop() {
    let t = EndTerm(end_part(
        EndRelation::Moment,
        Target::Damping,
        Coefficient::Constant,
        2,
    ));
    let a = lowest(&build(&Clamped, &Free, vec![Arc::new(t)]).unwrap(), 0.0, 3);
    let b = lowest(&build(&Clamped, &Free, vec![]).unwrap(), 0.0, 3);
    assert_eq!(a, b);
}

/// A flow-dependent part on a relation without a mass part would change
/// the eliminated constants with Γ_l: refused by name.
#[test]
fn flow_dependent_static_relations_are_refused() {
    let t = EndTerm(end_part(
        EndRelation::Shear,
        Target::Stiffness,
        Coefficient::Gravity,
        1,
    ));
    let err = build(&Clamped, &Free, vec![Arc::new(t)])
        .unwrap_err()
        .to_string();
    assert!(
        err.starts_with("the term `test-end-part` cannot be collocated: a flow-dependent part on an end or junction relation without a mass part"),
        "{err}"
    );
}
