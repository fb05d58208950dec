//! `planing converge`: the seed's time-history convergence study over integrators × sections ×
//! time steps (Figs 5, 6, 10–12 and Table 2), run in parallel with a progress bar and a
//! resumable journal.

use super::case_args::resolve_checked;
use super::out_args::out_dir;
use super::study_args::StudyCaseArgs;
use anyhow::{Context, Result};
use clap::Args;
use planing::integrate::Scheme;
use planing::io::case::{CaseError, CaseFile, QuadratureKind};
use planing::io::output::{create_dir, write_csv, write_json, write_text};
use planing::plausibility::Scope;
use planing::run::plot::conditions_short;
use planing::sweep::status::check_points;
use planing::sweep::{self, Outcome};
use planing::verify::converge::{self, ConvergeJob, ConvergeStudy, cost_table, rao_cost};
use planing::verify::grid::{StudyError, StudyWindow, record_run};
use planing::verify::plots::converge_figures;
use std::path::PathBuf;

/// Tolerance of the heave-RAO cost comparison: 0.5 % of the reference (the figure).
const RAO_TOLERANCE: f64 = 0.005;

#[derive(Args, Debug)]
pub struct ConvergeArgs {
    #[command(flatten)]
    pub case: StudyCaseArgs,
    /// Sections (uniform) or nodes per piece (gauss), comma separated [default: 40,80,120,160,200;
    /// gauss 2,4,6,8,10].
    #[arg(long, value_name = "LIST", value_delimiter = ',')]
    pub sections: Vec<usize>,
    /// Time steps (s), comma separated.
    #[arg(
        long,
        value_name = "LIST",
        value_delimiter = ',',
        default_value = "0.01,0.002,0.001,0.0005,0.0002"
    )]
    pub dt: Vec<f64>,
    /// Integrators, comma separated: pce, pca, rk4, rkm, rkf, dopri.
    #[arg(
        long,
        value_name = "LIST",
        value_delimiter = ',',
        default_value = "pce,pca,rk4,rkm,rkf"
    )]
    pub integrators: Vec<String>,
    /// Relative tolerances of dopri runs, comma separated.
    #[arg(
        long,
        value_name = "LIST",
        value_delimiter = ',',
        default_value = "1e-3,1e-4,1e-5,1e-6,1e-7"
    )]
    pub rtol: Vec<f64>,
    /// Sampling interval of dopri runs (s) [default: the largest --dt, the comparison grid].
    #[arg(long, value_name = "S")]
    pub sample_dt: Option<f64>,
    /// Quadrature: uniform or gauss [default: the case's].
    #[arg(long, value_name = "NAME")]
    pub quadrature: Option<String>,
    /// Runs of each grid point, keeping the shortest march wall time (timings on a shared
    /// machine); the histories of repeats are identical.
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub repeat: usize,
    /// Worker threads (1 for clean timings); default all cores.
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Output directory (created); default out/<case name>-converge.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Take runs already in the journal (DIR/converge.journal.jsonl) instead of running them.
    #[arg(long)]
    pub resume: bool,
}

/// 64-bit FNV-1a of the case text: names the case in journal keys, so a journal resumed with
/// another case runs everything again.
fn fingerprint(text: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{h:016x}")
}

pub fn run(args: &ConvergeArgs) -> Result<()> {
    let mut file: CaseFile = args.case.case_file()?;
    if let Some(q) = &args.quadrature {
        file.numerics.quadrature = match q.as_str() {
            "uniform" => QuadratureKind::Uniform,
            "gauss" => QuadratureKind::Gauss,
            other => {
                return Err(CaseError::invalid("--quadrature", other, "uniform or gauss").into());
            }
        };
    }
    // Every run marches the whole duration (no steady-state stop), so all share one window;
    // without a duration the default is then the ramp plus 20 encounter periods.
    file.numerics.steady_cycles = 0;
    let gauss = file.numerics.quadrature == QuadratureKind::Gauss;
    let resolutions = if !args.sections.is_empty() {
        args.sections.clone()
    } else if gauss {
        vec![2, 4, 6, 8, 10]
    } else {
        vec![40, 80, 120, 160, 200]
    };
    let integrators = args
        .integrators
        .iter()
        .map(|n| {
            n.parse::<Scheme>().map_err(|e| {
                CaseError::invalid("--integrators", e.name, "pce, pca, rk4, rkm, rkf, dopri")
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    if integrators.is_empty() || args.dt.is_empty() {
        return Err(
            CaseError::invalid("--integrators/--dt", "empty", "at least one of each").into(),
        );
    }
    if let Some(dt) = args.dt.iter().find(|&&dt| !(dt > 0.0 && dt.is_finite())) {
        return Err(CaseError::invalid("--dt", dt, "finite steps > 0 (s)").into());
    }
    let base = resolve_checked(&file, Scope::ALL)?;
    let grid_dt = args.dt.iter().copied().fold(f64::NAN, f64::max);
    let window = StudyWindow::new(&base, grid_dt).map_err(|e| match e {
        StudyError::Invalid {
            field,
            value,
            allowed,
        } => CaseError::Invalid {
            field: field.to_owned(),
            value,
            allowed,
        },
    })?;
    let sample_dt = args.sample_dt.unwrap_or(grid_dt);
    let jobs = converge::jobs(&integrators, &resolutions, &args.dt, &args.rtol, sample_dt);
    // Every grid point's case is validated before anything runs: bad input writes nothing.
    let cases = jobs
        .iter()
        .map(|j| {
            let mut f = file.clone();
            f.numerics.integrator = j.integrator;
            f.numerics.dt_s = j.dt_s;
            f.numerics.duration_s = Some(base.numerics.duration_s);
            if gauss {
                f.numerics.nodes_per_piece = j.resolution;
            } else {
                f.numerics.sections = j.resolution;
            }
            if let Some(r) = j.rtol {
                f.numerics.rtol = r;
            }
            f.resolve()
        })
        .collect::<Result<Vec<_>, _>>()?;
    let out = out_dir(&args.out, &base.name, "converge");
    create_dir(&out)?;
    let quadrature = base.numerics.quadrature.name();
    let print = fingerprint(&format!("{}{quadrature}", file.to_toml()));
    let indexed: Vec<(usize, ConvergeJob)> = jobs.iter().copied().enumerate().collect();
    let work = || {
        sweep::run(
            &indexed,
            None,
            |(_, j)| j.key(&print),
            Some(&out.join("converge.journal.jsonl")),
            args.resume,
            "converge",
            |(i, _)| {
                let mut best = record_run(&cases[*i], &window).map_err(|e| e.to_string())?;
                for _ in 1..args.repeat {
                    let again = record_run(&cases[*i], &window).map_err(|e| e.to_string())?;
                    best.cost.wall_time_s = best.cost.wall_time_s.min(again.cost.wall_time_s);
                }
                Ok(best)
            },
        )
    };
    let outcomes = match args.threads {
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build()
            .context("thread pool")?
            .install(work)?,
        None => work()?,
    };
    let (rows, reference) = converge::rows(&jobs, &outcomes, quadrature, &window)?;
    write_csv(&out.join("converge.csv"), &rows)?;
    let fixed_names: Vec<&str> = integrators
        .iter()
        .filter(|s| !s.is_adaptive())
        .map(|s| s.name())
        .collect();
    let mut table = String::new();
    for name in &fixed_names {
        if let Some(t) = cost_table(&rows, name) {
            table.push_str(&t);
            table.push('\n');
        }
    }
    write_text(&out.join("table2.md"), &table)?;
    let (fixed, adaptive) = rao_cost(&rows, reference, RAO_TOLERANCE);
    let failed = outcomes
        .iter()
        .filter(|o| matches!(o, Outcome::Failed(_)))
        .count();
    let study = ConvergeStudy {
        case: base.name.clone(),
        quadrature: quadrature.to_owned(),
        window,
        reference: reference.map(|k| rows[k].clone()),
        runs: rows.len(),
        failed,
        rao_tolerance: RAO_TOLERANCE,
        cheapest_fixed_rao: fixed,
        cheapest_adaptive_rao: adaptive,
    };
    write_json(&out.join("converge_summary.json"), &study)?;
    let reference_name = reference.map_or("rk4", |k| rows[k].integrator.as_str());
    converge_figures(
        &rows,
        reference_name,
        &format!("{} ({})", base.name, conditions_short(&base)),
        &out,
    )?;

    println!(
        "{}: {} runs ({} failed), {quadrature} quadrature, window {:.3}–{:.3} s on a {} s grid",
        base.name,
        rows.len(),
        failed,
        window.t_start_s(),
        window.t_end_s,
        window.grid_dt_s
    );
    for r in rows.iter().filter(|r| r.status.starts_with("failed")) {
        println!(
            "  {} {} sections dt {} s{}: {}",
            r.integrator,
            r.sections,
            r.dt_s,
            r.rtol.map(|t| format!(" rtol {t:e}")).unwrap_or_default(),
            r.status
        );
    }
    match &study.reference {
        Some(r) => println!(
            "reference: {} {} sections dt {} s{}",
            r.integrator,
            r.sections,
            r.dt_s,
            r.rtol.map(|t| format!(" rtol {t:e}")).unwrap_or_default()
        ),
        None => println!("no run finished: no reference"),
    }
    print!("{table}");
    for c in [&study.cheapest_fixed_rao, &study.cheapest_adaptive_rao]
        .into_iter()
        .flatten()
    {
        println!(
            "cheapest {} heave RAO within {}%: {} {} sections dt {} s{}: RAO {:.4} ({:+.3}%), {} rhs evaluations, {} steps ({} rejected), {:.3} s",
            if c.adaptive { "adaptive" } else { "fixed-step" },
            100.0 * RAO_TOLERANCE,
            c.integrator,
            c.sections,
            c.dt_s,
            c.rtol.map(|t| format!(" rtol {t:e}")).unwrap_or_default(),
            c.heave_rao,
            100.0 * c.relative_error,
            c.rhs_evaluations,
            c.steps,
            c.rejected_steps,
            c.wall_time_s
        );
    }
    println!("wrote {}", out.display());
    check_points(failed, rows.len(), "convergence runs", out.display())?;
    Ok(())
}
