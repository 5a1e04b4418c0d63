//! `pipedyn frequencies`: the complex frequencies at one Γ_l.

use clap::Args;
use pipedyn::stability::{
    ComplexFrequency, OrderFrequency, RootTolerance, Slot, StabilityAnalyzer, orders_within,
    sort_frequencies,
};
use serde_json::{Value, json};

use crate::common::GammaLArg;
use crate::common::{
    CaseArgs, CliError, EXIT_OK, Table, Units, case_header, case_json, check_worst, estimate_json,
    fmt, fmt_opt, ladder_json, print_json,
};

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "Complex frequencies ω (–) of w̄ ∝ e^(iωτ) at one dimensionless liquid velocity\n\
Γ_l: the eigenvalues with Re ω >= 0, ascending in Re ω, ties by Im ω (Im ω < 0 means growth).\n\
Each root is shown as computed: damping is never rounded away. Only a spectrum that is provably\n\
conservative-gyroscopic (checked structure, or the Hamiltonian pairing of its roots) has the\n\
rounding of its neutral roots put on the axis (docs/model.md §12). Also the\n\
mode orders (slots S = stable, D = divergence, F f = coupled-mode flutter) of docs/model.md §8, with\n\
Re ω in Hz and Im ω in 1/s.";

/// Complex frequencies ω at one Γ_l.
#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
#[command(mut_arg("gamma_l", |a| a.help(
    "Dimensionless liquid velocity Γ_l (–), finite, in [0, 1e6] [default: 4, the paper's working velocity]")))]
pub struct FrequenciesArgs {
    #[command(flatten)]
    velocity: GammaLArg,

    #[command(flatten)]
    case: CaseArgs,
}

/// The eigenvalues with Re ω >= 0 in the ordering rule (ascending Re, ties
/// by Im), as [`RootTolerance::reported`] gives them: exactly as computed,
/// except that a provably Hamiltonian spectrum has its neutral roots put on
/// the real axis and its axis roots on the imaginary one.
pub fn non_negative_half(freqs: &[ComplexFrequency], tol: &RootTolerance) -> Vec<ComplexFrequency> {
    let mut out: Vec<ComplexFrequency> = freqs
        .iter()
        .map(|&w| tol.reported(w))
        .filter(|w| w.re >= 0.0 || (w.re.abs() <= tol.re_at(*w)))
        .map(|w| {
            if w.re < 0.0 {
                ComplexFrequency::new(0.0, w.im)
            } else {
                w
            }
        })
        .collect();
    sort_frequencies(&mut out);
    out
}

/// ω as JSON with its dimensional counterparts.
pub fn omega_json(w: &ComplexFrequency, units: &Units) -> Value {
    json!({
        "re": w.re,
        "im": w.im,
        "re_hz": units.hz(w.re),
        "im_per_s": units.per_s(w.im),
    })
}

/// The table of mode orders that `frequencies` and `shapes` print: order,
/// slot, Re ω and Im ω (–), Re ω (Hz), then the command's own `last` column.
pub fn order_table(last: &str) -> Table {
    Table::new(&["order", "slot", "Re ω (–)", "Im ω (–)", "Re ω (Hz)", last])
}

/// A row of [`order_table`]: the 1-based `order`, the slot's code, Re ω and
/// Im ω to 6 significant digits, Re ω in Hz to 4 (`–` without a pipe),
/// then `last`.
pub fn order_row(
    order: usize,
    slot: Slot,
    omega: ComplexFrequency,
    units: &Units,
    last: String,
) -> Vec<String> {
    vec![
        order.to_string(),
        slot.code().to_string(),
        fmt(omega.re, 6),
        fmt(omega.im, 6),
        fmt_opt(units.hz(omega.re), 4),
        last,
    ]
}

/// One order as JSON.
pub fn order_json(k: usize, o: &OrderFrequency, units: &Units) -> Value {
    let w = o.omega;
    json!({
        "order": k + 1,
        "slot": o.slot.code().to_string(),
        "re": w.re,
        "im": w.im,
        "re_hz": units.hz(w.re),
        "im_per_s": units.per_s(w.im),
    })
}

/// Runs the subcommand.
pub fn run(args: &FrequenciesArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    let model = pipedyn::accuracy::Discretization::of(&loaded.case)?;
    let units = Units::of(&loaded.case);
    let mut analyzer = StabilityAnalyzer::new(&model);
    let (all, tol) = analyzer.frequencies_with_tolerance(args.velocity.gamma_l)?;
    let all = all.to_vec();
    let half = non_negative_half(&all, &tol);
    let ords = orders_within(&all, &tol);
    let k = loaded.case.orders().min(ords.len());
    let pattern: String = ords.iter().take(k).map(|o| o.slot.code()).collect();
    // Every listed order gets its estimate where the ladder's companions,
    // which have fewer modes, have it too; the reported ones
    // (solver.orders) are checked against solver.tolerance.
    let (ladder, errors) = if loaded.estimate {
        let (l, e) =
            pipedyn::estimate::order_errors(&loaded.case, args.velocity.gamma_l, &ords, k)?;
        (Some(l), e)
    } else {
        (None, Vec::new())
    };
    let error_of = |i: usize| errors.get(i).copied().flatten();
    check_worst(
        &loaded,
        &(0..k)
            .map(|i| {
                (
                    format!("ω of order {} at Γ_l = {}", i + 1, args.velocity.gamma_l),
                    error_of(i),
                )
            })
            .collect::<Vec<_>>(),
    );
    if args.case.json {
        print_json(json!({
            "command": "frequencies",
            "case": case_json(&loaded),
            "gamma_l": args.velocity.gamma_l,
            "u_l_m_per_s": units.u_l(args.velocity.gamma_l),
            "omega": half.iter().map(|w| omega_json(w, &units)).collect::<Vec<_>>(),
            "orders": ords.iter().enumerate().map(|(i, o)| {
                let mut j = order_json(i, o, &units);
                j["error_estimate"] = estimate_json(error_of(i));
                j
            }).collect::<Vec<_>>(),
            "pattern": pattern,
            "estimate": ladder_json(&loaded, ladder.as_ref()),
        }));
        return Ok(EXIT_OK);
    }
    out!("{}", case_header(&loaded));
    outln!(
        "\nΓ_l = {} (U_l = {} m/s); pattern of the lowest {k} orders: {pattern}\n",
        args.velocity.gamma_l,
        fmt_opt(units.u_l(args.velocity.gamma_l), 4)
    );
    outln!("Mode orders (S stable, D divergence, F f flutter pair):");
    let mut t = order_table("Im ω (1/s)");
    if loaded.estimate {
        t = Table::new(&[
            "order",
            "slot",
            "Re ω (–)",
            "Im ω (–)",
            "Re ω (Hz)",
            "Im ω (1/s)",
            "± |Δω| (–)",
        ]);
    }
    for (i, o) in ords.iter().enumerate() {
        let w = o.omega;
        let mut row = order_row(i + 1, o.slot, w, &units, fmt_opt(units.per_s(w.im), 4));
        if loaded.estimate {
            // "?": not estimable for a reported order (warned); "–": an
            // order above the companions' own.
            let none = if i < k { "?" } else { "–" };
            row.push(error_of(i).map_or(none.into(), |e| format!("{:.1e}", e.error)));
        }
        t.row(row);
    }
    out!("{}", t.render());
    if let Some(l) = &ladder {
        outln!(
            "Errors estimated from {} (docs/model.md §17).",
            l.describe()
        );
    }
    outln!("\nEigenvalues with Re ω >= 0 (ascending Re ω, ties by Im ω):");
    let mut t = Table::new(&["#", "Re ω (–)", "Im ω (–)", "Re ω (Hz)", "Im ω (1/s)"]);
    for (i, w) in half.iter().enumerate() {
        t.row(vec![
            (i + 1).to_string(),
            fmt(w.re, 6),
            fmt(w.im, 6),
            fmt_opt(units.hz(w.re), 4),
            fmt_opt(units.per_s(w.im), 4),
        ]);
    }
    out!("{}", t.render());
    Ok(EXIT_OK)
}

#[cfg(test)]
mod tests {
    use super::*;

    use pipedyn::stability::Structure;

    #[test]
    fn half_spectrum_keeps_the_axis_and_sorts() {
        let f = vec![
            ComplexFrequency::new(-2.0, 0.0),
            ComplexFrequency::new(-1e-15, 3.0),
            ComplexFrequency::new(1e-15, -3.0),
            ComplexFrequency::new(2.0, 1e-14),
        ];
        // A gyroscopic spectrum: neutral rounding is put on the axes.
        let tol = RootTolerance::new(&f, Structure::Gyroscopic);
        let h = non_negative_half(&f, &tol);
        assert_eq!(h.len(), 3);
        assert_eq!(h[0], ComplexFrequency::new(0.0, -3.0));
        assert_eq!(h[1], ComplexFrequency::new(0.0, 3.0));
        assert_eq!(h[2], ComplexFrequency::new(2.0, 0.0));
    }

    #[test]
    fn half_spectrum_of_a_damped_system_keeps_every_im_as_computed() {
        // docs/model.md §12: outside a Hamiltonian spectrum nothing is
        // rounded away, however small.
        let f = vec![
            ComplexFrequency::new(-2.0, 1e-7),
            ComplexFrequency::new(0.0, 3.0),
            ComplexFrequency::new(2.0, 1e-7),
        ];
        let tol = RootTolerance::new(&f, Structure::General);
        assert!(!tol.paired);
        let h = non_negative_half(&f, &tol);
        assert_eq!(h, vec![f[1], f[2]]);
    }
}
