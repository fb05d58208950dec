//! `planing calm`: a calm-water speed sweep, the model beside Savitsky (1964), with the
//! porpoising verdict at every speed; writes calm.csv, the trim/rise/resistance plots and
//! summary.json.

use super::case_args::{CaseChoice, RunNumerics, resolve_checked};
use super::format::{Table, write_table};
use super::out_args::StudyOutput;
use super::shard_args;
use anyhow::Result;
use clap::{ArgGroup, Args};
use planing::calm::measured;
use planing::calm::plots::{charts, particulars_label, write_plots};
use planing::calm::porpoising::PorpoisingSettings;
use planing::calm::speeds::{SpeedRange, SpeedUnit, below_planing_warning};
use planing::calm::summary::{CalmSummary, SummaryInputs};
use planing::calm::{CalmRow, sweep};
use planing::io::case::{CaseError, CaseFile};
use planing::io::output::{create_dir, write_json};
use planing::io::presets;
use planing::plausibility::Scope;
use planing::sweep::shard::Shard;
use planing::sweep::status::check_points;
use std::time::Instant;

/// The case of a calm sweep: a case file or a preset and its numerics. No speed (the sweep
/// gives the speeds) and no wave (calm sweeps run in calm water), so `calm --help` offers only
/// what calm accepts. The tail's help says what it means per speed.
#[derive(Args, Debug, Clone)]
#[command(mut_arg("duration", |a| a.help("Simulated time of each speed's calm march (s); default 20")))]
#[command(mut_arg("stability", |a| a.help(
    "How each speed's stability is judged: eigen (default: eigenvalues of the linearised system), \
     march (the time-domain porpoising march) or both"
)))]
pub struct CalmCase {
    #[command(flatten)]
    pub choice: CaseChoice,
    #[command(flatten)]
    pub numerics: RunNumerics,
}

impl CalmCase {
    /// The case file with the numerics overrides applied (not yet validated); its speed and
    /// wave are left as the file gives them.
    pub fn case_file(&self) -> Result<CaseFile> {
        let mut f = self.choice.case_file()?;
        self.numerics.apply(&mut f)?;
        Ok(f)
    }
}

#[derive(Args, Debug)]
#[command(group(ArgGroup::new("speed_range").args(["speeds", "speeds_m_s"]).required(true)))]
pub struct CalmArgs {
    #[command(flatten)]
    pub case: CalmCase,
    /// Speeds as Fridsma's V/√L (knots/√feet): FROM:TO:STEP, e.g. 4:6:0.5 (TO included when
    /// it is a whole number of steps). The speeds replace the case's [speed]; its [wave] is
    /// ignored (calm water).
    #[arg(long, value_name = "FROM:TO:STEP")]
    pub speeds: Option<String>,
    /// Speeds in m/s: FROM:TO:STEP.
    #[arg(long, value_name = "FROM:TO:STEP")]
    pub speeds_m_s: Option<String>,
    #[command(flatten)]
    pub output: StudyOutput,
    /// Run only shard I of N of the speeds (speed k with k mod N = I) into DIR/shards/I-of-N;
    /// it resumes from its own journal. `planing merge DIR` joins the shards.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// Pitch double amplitude (deg) above which a calm run's cycles count as porpoising.
    #[arg(long, value_name = "DEG", default_value_t = 0.1)]
    pub porpoising_threshold_deg: f64,
    /// Number of final cycles that must all exceed the threshold.
    #[arg(long, value_name = "N", default_value_t = 5)]
    pub porpoising_cycles: usize,
    /// Start transient left out of the judged window (s); default half the march
    /// (the march lasts --duration, default 20 s).
    #[arg(long, value_name = "S")]
    pub transient: Option<f64>,
    /// Initial pitch disturbance from the steady attitude (deg).
    #[arg(long, value_name = "DEG", default_value_t = 0.2)]
    pub disturbance_deg: f64,
}

/// File names inside the output directory.
const CSV_STEM: &str = "calm";
const SUMMARY_NAME: &str = "summary.json";
/// `<sweep>.journal.jsonl`, as rao, converge and validate name theirs.
const JOURNAL_NAME: &str = "calm.journal.jsonl";
/// The name calm journals had before (read on --resume, renamed to [`JOURNAL_NAME`]).
const OLD_JOURNAL_NAME: &str = "calm-journal.jsonl";

pub fn run(args: &CalmArgs) -> Result<()> {
    let clock = Instant::now();
    let shard = args.shard.as_deref().map(Shard::parse).transpose()?;
    let (text, unit, flag) = match (&args.speeds, &args.speeds_m_s) {
        (Some(t), _) => (t, SpeedUnit::VOverSqrtL, "--speeds"),
        (None, Some(t)) => (t, SpeedUnit::MetresPerSecond, "--speeds-m-s"),
        (None, None) => unreachable!("clap requires --speeds or --speeds-m-s"),
    };
    let range = SpeedRange::parse(text, unit)
        .map_err(|e| CaseError::invalid(flag, format!("\"{text}\""), e))?;

    let mut warnings = Vec::new();
    let mut file = args.case.case_file()?;
    if file.wave.take().is_some() {
        warnings.push("the case's [wave] is ignored: calm sweeps run in calm water".to_owned());
    }
    let defaults = PorpoisingSettings::default();
    let duration_s = *file.numerics.duration_s.get_or_insert(defaults.duration_s);
    // The speeds are the sweep's own: the case's [speed] is not checked.
    let case = resolve_checked(&file, Scope::NO_SPEED_OR_WAVE)?;
    let settings = PorpoisingSettings {
        duration_s,
        transient_s: args.transient.unwrap_or(0.5 * duration_s),
        disturbance_rad: args.disturbance_deg.to_radians(),
        threshold_rad: args.porpoising_threshold_deg.to_radians(),
        cycles: args.porpoising_cycles,
    };
    settings.validate(case.numerics.dt_s).map_err(|e| {
        let flag = match e.field {
            "duration_s" => "--duration",
            "transient_s" => "--transient",
            "disturbance_rad" => "--disturbance-deg",
            "threshold_rad" => "--porpoising-threshold-deg",
            _ => "--porpoising-cycles",
        };
        CaseError::invalid(flag, e.value, e.allowed)
    })?;
    let speeds = range.speeds_m_s(case.hull.length_m);
    if let Some(w) = below_planing_warning(
        &speeds,
        case.hull.length_m,
        case.hull.beam_m,
        case.water.gravity_m_s2,
    ) {
        warnings.push(w);
    }
    for w in &warnings {
        eprintln!("warning: {w}");
    }

    let (particulars, measured_points) = match &args.case.choice.preset {
        Some(name) => (
            presets::particulars(name).unwrap_or("case-file"),
            presets::fridsma_model(name)
                .map(measured::points_for)
                .unwrap_or_default(),
        ),
        None => ("case-file", Vec::new()),
    };
    let out = args.output.dir(&case.name, "calm");
    create_dir(&out)?;
    if let Some(shard) = shard {
        let part: Vec<f64> = (0..speeds.len())
            .filter(|&k| shard.contains(k))
            .map(|k| speeds[k])
            .collect();
        return shard_args::run_shard(
            shard,
            &out,
            JOURNAL_NAME,
            shard_args::own_args(),
            speeds.len(),
            |journal| {
                sweep(&case, &part, &settings, particulars, Some(journal), true)?;
                Ok(None)
            },
        );
    }
    let journal = out.join(JOURNAL_NAME);
    let old_journal = out.join(OLD_JOURNAL_NAME);
    if args.output.resume && !journal.exists() && old_journal.exists() {
        std::fs::rename(&old_journal, &journal)?;
        eprintln!(
            "note: renamed the journal {} to {} (the name every sweep's journal now has)",
            old_journal.display(),
            journal.display()
        );
    }
    let resumed = args.output.resume && journal.exists();
    let result = sweep(
        &case,
        &speeds,
        &settings,
        particulars,
        Some(&journal),
        args.output.resume,
    )?;

    for r in &result.rows {
        if r.savitsky_in_range != Some(true) && !r.savitsky_notes.is_empty() {
            eprintln!(
                "warning: Savitsky at V/√L {:.2}: {}",
                r.speed.v_over_sqrt_l, r.savitsky_notes
            );
        }
        if !r.model_notes.is_empty() {
            eprintln!(
                "warning: model at V/√L {:.2}: {}",
                r.speed.v_over_sqrt_l, r.model_notes
            );
        }
        if !r.error.is_empty() {
            eprintln!(
                "warning: model at V/√L {:.2}: {}",
                r.speed.v_over_sqrt_l, r.error
            );
        }
    }
    let tables = write_table(
        &out,
        &args.output.format.format,
        &Table {
            stem: CSV_STEM,
            dim: "v_over_sqrt_l",
            title: "planing calm: calm-water speed sweep",
            file: &file,
            case: &case,
            rows: &result.rows,
        },
    )?;
    let plot_files = write_plots(
        &out,
        &charts(&case, particulars, &result.rows, &measured_points),
    )?;
    let mut files = tables;
    files.extend(
        plot_files
            .iter()
            .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned())),
    );
    files.push(SUMMARY_NAME.to_owned());
    let summary = CalmSummary::new(
        &result,
        SummaryInputs {
            file: &file,
            case: &case,
            particulars,
            range,
            settings: &settings,
            warnings,
            resumed,
            wall_time_s: clock.elapsed().as_secs_f64(),
            files,
        },
    );
    write_json(&out.join(SUMMARY_NAME), &summary)?;
    print_table(&case.name, particulars, &result.rows);
    match &summary.lowest_porpoising {
        Some(l) => println!(
            "lowest porpoising speed: V/√L {:.2} ({:.3} m/s, {:.2} kn), {:?}{}{}",
            l.speed.v_over_sqrt_l,
            l.speed.speed_m_s,
            planing::units::knots_from_m_s(l.speed.speed_m_s),
            l.verdict,
            l.pitch_double_amplitude_deg
                .map(|d| format!(", pitch double amplitude {d:.3}°"))
                .unwrap_or_default(),
            match l.next_lower_v_over_sqrt_l {
                Some(v) => format!("; V/√L {v:.2} does not porpoise"),
                None => "; it is the lowest speed swept".to_owned(),
            }
        ),
        None => println!(
            "no porpoising at the speeds swept (threshold {} ° pitch double amplitude over {} cycles)",
            args.porpoising_threshold_deg, args.porpoising_cycles
        ),
    }
    println!(
        "{} speeds ({} failed), {:.2} s wall; wrote {}",
        result.rows.len(),
        summary.points_failed,
        summary.wall_time_s,
        out.display()
    );
    check_points(
        summary.points_failed,
        result.rows.len(),
        "calm speeds",
        out.display(),
    )?;
    Ok(())
}

fn cell(x: Option<f64>, digits: usize) -> String {
    x.map(|v| format!("{v:.digits$}"))
        .unwrap_or_else(|| "—".to_owned())
}

fn print_table(name: &str, particulars: &str, rows: &[CalmRow]) {
    println!("{name} ({}), calm water:", particulars_label(particulars));
    println!(
        "{:>6} {:>7} {:>6} {:>8} {:>8} {:>8} {:>8} {:>8} | {:>8} {:>8} {:>8} {:>5} | verdict (pitch DA deg, period s)",
        "V/√L",
        "U m/s",
        "kn",
        "trim°",
        "rise/B",
        "R_T/Δ",
        "R_T kN",
        "P_E kW",
        "S trim°",
        "S rise/B",
        "S R_T/Δ",
        "S ok"
    );
    for r in rows {
        println!(
            "{:>6.2} {:>7.3} {:>6.2} {:>8} {:>8} {:>8} {:>8} {:>8} | {:>8} {:>8} {:>8} {:>5} | {}{}",
            r.speed.v_over_sqrt_l,
            r.speed.speed_m_s,
            r.speed.speed_kn,
            cell(r.trim_deg, 3),
            cell(r.cg_rise_over_beam, 4),
            cell(r.resistance_over_weight, 4),
            cell(r.resistance_kn, 3),
            cell(r.effective_power_kw, 2),
            cell(r.savitsky_trim_deg, 3),
            cell(r.savitsky_cg_rise_over_beam, 4),
            cell(r.savitsky_resistance_over_weight, 4),
            match r.savitsky_in_range {
                Some(true) => "yes",
                Some(false) => "no",
                None => "—",
            },
            r.verdict
                .map(|v| format!("{v:?}").to_lowercase())
                .unwrap_or_else(|| "—".to_owned()),
            match (r.pitch_double_amplitude_deg, r.porpoising_period_s) {
                (Some(a), Some(p)) => format!(" ({a:.3}, {p:.3})"),
                (Some(a), None) => format!(" ({a:.3})"),
                _ => String::new(),
            }
        );
    }
}
