//! `planing run`: one case, written to history.csv and summary.json.

use super::case_args::CaseArgs;
use super::format::{Table, TableFormat, write_table};
use anyhow::Result;
use clap::Args;
use planing::diagnostics::{check_case, require_steady};
use planing::io::output::{create_dir, write_json};
use planing::io::summary::RunSummary;
use planing::run::run_case;
use planing::strip::quadrature::QuadratureChoice;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct RunArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Output directory (created); default out/<case name>.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Fail (exit 1, no files) when the calm run porpoises, instead of reporting the unstable
    /// equilibrium with its limit cycle.
    #[arg(long)]
    pub require_steady: bool,
    /// Table file format(s): csv, netcdf, or both (csv,netcdf).
    #[arg(long, value_enum, value_delimiter = ',', default_value = "csv")]
    pub format: Vec<TableFormat>,
}

pub fn run(args: &RunArgs) -> Result<()> {
    let file = args.case.case_file()?;
    let case = file.resolve()?;
    for w in check_case(&case) {
        eprintln!("warning: {w}");
    }
    let result = run_case(&case)?;
    if args.require_steady {
        require_steady(&result.stability, result.equilibrium.trim_deg.to_radians())?;
    }
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(&case.name));
    create_dir(&out)?;
    write_table(
        &out,
        &args.format,
        &Table {
            stem: "history",
            dim: "t_s",
            title: "planing run: history",
            file: &file,
            case: &result.case,
            rows: &result.history,
        },
    )?;
    let summary = RunSummary::new(&file, &result);
    write_json(&out.join("summary.json"), &summary)?;
    // The case's own warnings were printed before the run; the rest come from the run.
    for w in summary.warnings.iter().skip(check_case(&case).len()) {
        eprintln!("warning: {}", w.message);
    }
    print_summary(&summary);
    println!("wrote {}", out.display());
    Ok(())
}

fn print_summary(s: &RunSummary) {
    let e = &s.equilibrium;
    println!(
        "{}: U = {:.3} m/s (V/√L {:.2}, C_v {:.2}), {} {}, dt {} s",
        s.resolved.name,
        s.resolved.speed_m_s,
        s.v_over_sqrt_l,
        s.beam_froude,
        s.resolved.numerics.integrator,
        quadrature_label(&s.resolved.numerics.quadrature),
        s.resolved.numerics.dt_s
    );
    println!(
        "calm water: trim {:.3}°, CG rise {:.4} m ({:.3} B), R_T/Δ {:.4} (pressure {:.4}, friction {:.4}), wetted keel {:.3} m",
        e.trim_deg,
        e.cg_rise_m,
        e.cg_rise_over_beam,
        e.resistance_over_weight,
        e.pressure_resistance_over_weight,
        e.friction_resistance_over_weight,
        e.wetted_keel_m
    );
    if e.stable {
        println!(
            "stable: the calm run settles at trim {:.3}°",
            e.settled_trim_deg
        );
    } else {
        println!(
            "UNSTABLE: the calm run porpoises, pitch double amplitude {:.3}°{}",
            e.pitch_double_amplitude_deg,
            e.oscillation_period_s
                .map(|p| format!(", period {p:.3} s"))
                .unwrap_or_default()
        );
    }
    if let Some(r) = &s.response {
        println!(
            "waves: heave RAO {:.3}, pitch RAO {:.3}, CG accel {:.3} g, bow accel {:.3} g (mean upward peaks over {} cycles)",
            r.heave_rao, r.pitch_rao, r.cg_accel_g, r.bow_accel_g, r.cycles
        );
        println!(
            "phase to the crest at G: heave {:.1}°, pitch {:.1}°; {} at t = {:.2} s after {} cycles past the ramp",
            r.heave_phase_deg,
            r.pitch_phase_deg,
            if r.steady.converged {
                "steady"
            } else {
                "NOT steady (maximum duration reached; statistics of an unsteady record)"
            },
            r.steady.stop_time_s,
            r.steady.cycles_run
        );
        if r.steady.period_cycles > 1 {
            println!(
                "period {}: the response repeats every {} encounter cycles; double amplitude over the whole {}-cycle: heave {:.3} H, pitch {:.3} kH",
                r.steady.period_cycles,
                r.steady.period_cycles,
                r.steady.period_cycles,
                r.heave_n_cycle_double_amplitude,
                r.pitch_n_cycle_double_amplitude
            );
        }
        if let Some(f) = r.flight.filter(|f| f.flew()) {
            println!(
                "flights in the analysed window: {} ({:.1} % of the time airborne), re-entry peaks at G {:.3} g mean / {:.3} g highest, bow {:.3} g / {:.3} g",
                f.flights,
                100.0 * f.airborne_fraction,
                f.reentry_cg_accel_mean_g.unwrap_or(f64::NAN),
                f.reentry_cg_accel_highest_g.unwrap_or(f64::NAN),
                f.reentry_bow_accel_mean_g.unwrap_or(f64::NAN),
                f.reentry_bow_accel_highest_g.unwrap_or(f64::NAN)
            );
        }
    }
    let f = &s.flight;
    if f.flew() {
        println!(
            "the hull left the water {} times ({:.3} s airborne in all, longest flight {:.3} s)",
            f.flights, f.time_airborne_s, f.longest_flight_s
        );
    }
    println!(
        "{} steps, {} rhs evaluations, {:.3} s wall",
        s.steps, s.rhs_evaluations, s.wall_time_s
    );
}

/// "100 stations" for uniform strips, "Gauss–Legendre, 10 nodes per wetted piece" otherwise.
fn quadrature_label(q: &QuadratureChoice) -> String {
    match q {
        QuadratureChoice::Uniform { sections } => format!("{sections} stations"),
        QuadratureChoice::Gauss { nodes_per_piece } => {
            format!("Gauss–Legendre, {nodes_per_piece} nodes per wetted piece")
        }
    }
}
