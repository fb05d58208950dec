//! Design sweeps: one study (the calm running condition, or a regular-wave run) over many cases
//! made by setting case-file keys ([`super::vary`]). Every case is built and resolved before
//! anything runs; the cases run in parallel through [`super::run`] (progress bar, resumable
//! journal, clean interruption), all of them or one shard's ([`super::shard`]).
//!
//! The result is one table, sweep.csv: `case_index`, the swept keys, `status` (`ok`, `failed`,
//! or for waves `unsteady`: no steady state within the maximum duration, see
//! [`crate::sweep::status`]) and `reason` (the study's reason or error text), then every other
//! column of the study's own table (calm.csv's for `calm`,
//! rao.csv's for `waves`). sweep.json holds the settings, and sweep.svg/.png plot chosen columns
//! against one swept key, one line per combination of the other keys. All three are made from
//! the table alone ([`write_results`]), so the files of a merged sharded sweep are those of the
//! same sweep run in one go, byte for byte.

use super::slurm::CaseCost;
use super::status::PointStatus;
use super::vary::{Design, Vary, display};
use super::{Outcome, SweepError, content_key};
use crate::calm::{CalmRow, calm_row, case_at_speed};
use crate::equilibrium::PorpoisingSettings;
use crate::integrate::Scheme;
use crate::io::case::{Case, CaseError, CaseFile, QuadratureKind};
use crate::io::dataset::Dataset;
use crate::io::netcdf::{NetcdfError, write_netcdf};
use crate::io::output::{OutputError, write_dataset_csv, write_json};
use crate::io::plot::{Chart, Figure as _, Panel, PlotError};
use crate::io::presets::regular_wave;
use crate::plausibility::{Refusal, Scope, resolve_checked};
use crate::rao::{DEFAULT_H_OVER_B, RaoRow};
use crate::run::{CalmCondition, calm_condition, rest_attitude, run_case_with};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// File names a design sweep writes in its output directory.
pub const CSV_NAME: &str = "sweep.csv";
pub const JSON_NAME: &str = "sweep.json";
/// The table as netCDF (`--format netcdf`).
pub const NC_NAME: &str = "sweep.nc";
pub const PLOT_STEM: &str = "sweep";
pub const JOURNAL_NAME: &str = "sweep.journal.jsonl";

/// Sweeps with more cases than this are not plotted (the plot would be unreadable and slow).
pub const MAX_PLOT_CASES: usize = 20_000;

/// The study run for every case.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Study {
    /// The calm running condition at the case's speed (`planing calm`'s row): trim, CG rise,
    /// resistance beside Savitsky, the porpoising verdict.
    Calm,
    /// A regular-wave run (`planing rao`'s row): RAOs, phases, accelerations.
    Waves,
}

impl Study {
    /// `calm` or `waves`. `irregular` is named but refused: the model has no irregular seas yet.
    pub fn parse(text: &str) -> Result<Self, CaseError> {
        match text {
            "calm" => Ok(Study::Calm),
            "waves" => Ok(Study::Waves),
            "irregular" => Err(CaseError::Invalid {
                field: "--what".into(),
                value: "irregular".into(),
                allowed: "calm or waves: irregular seas are not in the model yet".into(),
            }),
            other => Err(CaseError::Invalid {
                field: "--what".into(),
                value: other.into(),
                allowed: "calm or waves".into(),
            }),
        }
    }

    /// The columns plotted when none are chosen.
    pub fn default_plot_columns(self) -> &'static [&'static str] {
        match self {
            Study::Calm => &["resistance_over_weight", "trim_deg"],
            Study::Waves => &["heave_rao", "pitch_rao", "cg_accel_g", "bow_accel_g"],
        }
    }
}

/// How the cases were given (recorded in sweep.json).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Source {
    /// The product of these lists, the first key outermost.
    Vary(Vec<Vary>),
    /// The rows of this CSV file.
    CasesFile(PathBuf),
}

/// Everything that determines a sweep's results and files: sweep.json.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Settings {
    pub study: Study,
    /// The base case (before the keys are set), with the study's adjustments: `calm` drops the
    /// `[wave]` and sets the march duration; `waves` gives a calm case a regular wave of H/B
    /// [`DEFAULT_H_OVER_B`] whose length must then be swept.
    pub base: CaseFile,
    pub source: Source,
    pub keys: Vec<String>,
    pub cases: usize,
    /// Calm study: how the porpoising march is judged (its duration is each case's).
    pub porpoising: PorpoisingSettings,
    /// Which particulars label the calm rows (`seed-table-1`, `fridsma-r1275`, `case-file`).
    pub particulars: String,
    pub plot_x: String,
    pub plot_y: Vec<String>,
}

/// One case, resolved.
#[derive(Clone, Debug)]
pub struct Job {
    pub index: usize,
    pub file: CaseFile,
    pub case: Case,
    /// Journal key: the study, the case file and the study's settings.
    pub key: String,
}

impl Job {
    /// An upper bound on the time steps this case marches: `calm`, the running-attitude search
    /// and the porpoising march (counted twice, as the attitude search may march once more);
    /// `waves`, that plus the wave run to its maximum duration.
    pub fn steps_upper_bound(&self, study: Study, porpoising: &PorpoisingSettings) -> f64 {
        let n = &self.case.numerics;
        let calm_s = match study {
            Study::Calm => n.duration_s,
            Study::Waves => porpoising.duration_s,
        };
        let wave_s = match study {
            Study::Calm => 0.0,
            Study::Waves => n.duration_s,
        };
        (2.0 * calm_s + wave_s) / n.dt_s
    }
}

/// A sweep ready to run: its settings and every case resolved.
#[derive(Clone, Debug)]
pub struct Prepared {
    pub settings: Settings,
    pub jobs: Vec<Job>,
    /// The header of sweep.csv.
    pub header: Vec<String>,
    /// Plausibility warnings of the cases, each once.
    pub warnings: Vec<String>,
}

/// sweep.csv in memory: the header and one record per case, in case order.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// The table as a dataset over `case_index`: text columns, each cell as written (the bytes of
    /// sweep.csv); [`Dataset::typed`] reads the numbers.
    pub fn dataset(&self) -> Dataset {
        Dataset::from_text("case_index", &self.header, &self.rows)
    }

    fn column(&self, name: &str) -> Option<usize> {
        self.header.iter().position(|h| h == name)
    }

    /// How many cases failed.
    pub fn failed(&self) -> usize {
        let s = self.column("status").unwrap_or(0);
        self.rows.iter().filter(|r| r[s] == "failed").count()
    }
}

/// The study's own columns (the header of calm.csv or rao.csv), from a blank row.
fn study_header(study: Study, case: &Case) -> Vec<String> {
    let text = match study {
        Study::Calm => csv_of(&[CalmRow::blank(case, "")]),
        Study::Waves => csv_of(&[RaoRow::failed(case, 0.0, 0.0, String::new())]),
    };
    csv::Reader::from_reader(text.as_bytes())
        .headers()
        .map(|h| h.iter().map(str::to_owned).collect())
        .unwrap_or_default()
}

/// The swept-key columns, then `status` and `reason`; the study's own columns follow except a
/// `status`/`reason` of its own (the sweep's say the same).
fn own_columns(keys: &[String]) -> Vec<String> {
    let mut h = vec!["case_index".to_owned()];
    h.extend(keys.iter().cloned());
    h.push("status".into());
    h.push("reason".into());
    h
}

fn kept_study_columns(study_header: &[String]) -> Vec<usize> {
    (0..study_header.len())
        .filter(|&i| study_header[i] != "status" && study_header[i] != "reason")
        .collect()
}

/// Build and resolve every case, check the plot choice; nothing runs.
///
/// `base` is the case the keys are set in; `plot_x` (default the first key) must be a swept key
/// with numeric values, `plot_y` (default [`Study::default_plot_columns`]) columns of the
/// study's table.
///
/// Errors: [`CaseError::Invalid`] naming the key and value of the first case that is not valid.
pub fn prepare(
    mut base: CaseFile,
    design: Design,
    source: Source,
    study: Study,
    particulars: &str,
    plot_x: Option<&str>,
    plot_y: Option<&[String]>,
) -> Result<Prepared, CaseError> {
    match study {
        Study::Calm => {
            base.wave = None;
            // Without a duration, `planing calm`'s default march.
            base.numerics
                .duration_s
                .get_or_insert(PorpoisingSettings::default().duration_s);
        }
        Study::Waves => {
            if base.wave.is_none()
                && !design
                    .keys
                    .iter()
                    .any(|k| k == "wave.length_over_hull" || k == "wave.length_m")
            {
                return Err(CaseError::invalid(
                    "--what",
                    "waves with a calm case",
                    format!(
                        "a case with a [wave], or a swept wave.length_over_hull or wave.length_m (H/B is then {DEFAULT_H_OVER_B} unless swept too)"
                    ),
                ));
            }
            if base.wave.is_none() {
                let mut w = regular_wave(DEFAULT_H_OVER_B, 1.0);
                w.length_over_hull = None;
                base.wave = Some(w);
            }
        }
    }
    let porpoising = PorpoisingSettings::default();
    let mut jobs = Vec::with_capacity(design.cases.len());
    let mut warnings: Vec<String> = Vec::new();
    for index in 0..design.cases.len() {
        let file = design.case_file(&base, index)?;
        // Valid, and a plausible planing craft as for a case file given to `run`
        // (crate::plausibility): an error refuses the sweep, warnings are kept once each.
        let scope = Scope {
            speed: true,
            wave: study == Study::Waves,
        };
        let refused = |value: String, what: &str, e: &dyn std::fmt::Display| {
            CaseError::invalid(
                &design.keys.join(", "),
                value,
                format!("values for which case {index} {what}: {e}"),
            )
        };
        let case = match resolve_checked(&file, scope) {
            Ok((case, found)) => {
                for w in found {
                    let text = w.to_string();
                    if !warnings.contains(&text) {
                        warnings.push(text);
                    }
                }
                case
            }
            Err(Refusal::Invalid(e)) => {
                let values: Vec<_> = design.cases[index].iter().map(display).collect();
                return Err(refused(values.join(", "), "is valid; it is not", &e));
            }
            Err(Refusal::Implausible(e)) => {
                let value = design.describe(index);
                return Err(refused(value, "is a plausible planing craft", &e));
            }
        };
        if study == Study::Calm {
            let settings = porpoising.with_march(case.numerics.duration_s);
            settings.validate(case.numerics.dt_s).map_err(|e| {
                CaseError::invalid(
                    &design.keys.join(", "),
                    design.describe(index),
                    format!("values for which case {index}'s calm march is valid: {e}"),
                )
            })?;
        }
        let key = content_key("sweep", &(study, &file, &porpoising, particulars));
        jobs.push(Job {
            index,
            file,
            case,
            key,
        });
    }
    let first = jobs
        .first()
        .ok_or_else(|| CaseError::invalid("--vary/--cases", "(no cases)", "at least one case"))?;
    let study_cols = study_header(study, &first.case);
    let mut header = own_columns(&design.keys);
    let kept = kept_study_columns(&study_cols);
    header.extend(kept.iter().map(|&i| study_cols[i].clone()));

    let plot_x = plot_x.unwrap_or(&design.keys[0]).to_owned();
    let Some(xi) = design.keys.iter().position(|k| *k == plot_x) else {
        return Err(CaseError::invalid(
            "--plot-x",
            &plot_x,
            format!("one of the swept keys: {}", design.keys.join(", ")),
        ));
    };
    if let Some(bad) = design
        .cases
        .iter()
        .map(|c| &c[xi])
        .find(|v| !matches!(v, toml::Value::Integer(_) | toml::Value::Float(_)))
    {
        return Err(CaseError::invalid(
            "--plot-x",
            format!("{plot_x} (value {})", display(bad)),
            "a swept key whose values are numbers",
        ));
    }
    let plot_y: Vec<String> = match plot_y {
        Some(cols) => cols.to_vec(),
        None => study
            .default_plot_columns()
            .iter()
            .map(|s| (*s).to_owned())
            .collect(),
    };
    if plot_y.is_empty() {
        return Err(CaseError::invalid(
            "--plot-y",
            "(empty)",
            "at least one column",
        ));
    }
    for y in &plot_y {
        if !study_cols.contains(y) {
            return Err(CaseError::invalid(
                "--plot-y",
                y,
                format!("columns of the study's table: {}", study_cols.join(", ")),
            ));
        }
    }
    Ok(Prepared {
        settings: Settings {
            study,
            base,
            source,
            keys: design.keys.clone(),
            cases: jobs.len(),
            porpoising,
            particulars: particulars.to_owned(),
            plot_x,
            plot_y,
        },
        jobs,
        header,
        warnings,
    })
}

/// A finished sweep (or shard): its table and what was computed.
#[derive(Clone, Debug)]
pub struct Finished {
    pub table: Table,
    /// Cases computed now (the rest came from the journal).
    pub computed: usize,
    pub wall_time_s: f64,
}

/// Run the cases `keep` selects (all of them for an unsharded sweep). With a journal, finished
/// cases are appended to it; with `resume`, cases already in it are not run again.
pub fn run(
    prepared: &Prepared,
    keep: &dyn Fn(usize) -> bool,
    journal: Option<&Path>,
    resume: bool,
) -> Result<Finished, SweepError> {
    let clock = Instant::now();
    let jobs: Vec<&Job> = prepared.jobs.iter().filter(|j| keep(j.index)).collect();
    let computed = AtomicUsize::new(0);
    let s = &prepared.settings;
    let rows: Vec<Vec<String>> = match s.study {
        Study::Calm => study_rows(prepared, &jobs, journal, resume, "sweep (calm)", |j| {
            computed.fetch_add(1, Ordering::Relaxed);
            calm_case(j, s)
        })?,
        Study::Waves => {
            // The calm condition every wave run starts from, once per distinct calm case,
            // computed when a case first needs it (not for cases taken from the journal).
            let calm_keys: Vec<String> = jobs.iter().map(|j| calm_key(&j.case)).collect();
            let mut distinct: Vec<&String> = calm_keys.iter().collect();
            distinct.sort();
            distinct.dedup();
            let cells: Vec<OnceLock<Result<CalmCondition, String>>> =
                distinct.iter().map(|_| OnceLock::new()).collect();
            let slot: Vec<usize> = calm_keys
                .iter()
                .map(|k| distinct.binary_search(&k).unwrap_or(0))
                .collect();
            let position: std::collections::HashMap<usize, usize> =
                jobs.iter().enumerate().map(|(i, j)| (j.index, i)).collect();
            study_rows(prepared, &jobs, journal, resume, "sweep (waves)", |j| {
                computed.fetch_add(1, Ordering::Relaxed);
                let cell = &cells[slot[position[&j.index]]];
                let calm = cell
                    .get_or_init(|| {
                        calm_condition(&calm_case_of(&j.case))
                            .map_err(|e| format!("calm condition: {e}"))
                    })
                    .clone()?;
                wave_case(j, calm)
            })?
        }
    };
    Ok(Finished {
        table: Table {
            header: prepared.header.clone(),
            rows,
        },
        computed: computed.into_inner(),
        wall_time_s: clock.elapsed().as_secs_f64(),
    })
}

/// A study's row as the sweep records it.
trait StudyRow: Serialize + DeserializeOwned + Send + Clone {
    /// The row of `job` when its run failed with `reason`.
    fn failed(job: &Job, s: &Settings, reason: String) -> Self;
    /// Its status, and the reason for it (empty when done).
    fn status(&self) -> (PointStatus, String);
}

impl StudyRow for CalmRow {
    fn failed(job: &Job, s: &Settings, reason: String) -> Self {
        let mut r = CalmRow::blank(&job.case, &s.particulars);
        r.status = PointStatus::Failed;
        r.error = reason;
        r
    }
    fn status(&self) -> (PointStatus, String) {
        (self.status, self.error.clone())
    }
}

impl StudyRow for RaoRow {
    fn failed(job: &Job, _: &Settings, reason: String) -> Self {
        let (l, h) = wave_ratios(&job.case);
        RaoRow::failed(&job.case, l, h, reason)
    }
    fn status(&self) -> (PointStatus, String) {
        (self.status, self.reason.clone())
    }
}

/// `study` over `jobs` through the journalled runner (`what` names it on the progress bar): a
/// failed case is its study's failed row; each row is recorded with its case's design values.
fn study_rows<T: StudyRow>(
    prepared: &Prepared,
    jobs: &[&Job],
    journal: Option<&Path>,
    resume: bool,
    what: &str,
    study: impl Fn(&Job) -> Result<T, String> + Sync,
) -> Result<Vec<Vec<String>>, SweepError> {
    let outcomes = super::run(
        jobs,
        None,
        |j| j.key.clone(),
        journal,
        resume,
        what,
        |j| study(j),
    )?;
    Ok(jobs
        .iter()
        .zip(outcomes)
        .map(|(j, o)| {
            let row = match o {
                Outcome::Done(r) => r,
                Outcome::Failed(e) => T::failed(j, &prepared.settings, e),
            };
            let (status, reason) = row.status();
            record(prepared, j, status, reason, &row)
        })
        .collect())
}

/// λ/L and H/B of a wave case.
fn wave_ratios(case: &Case) -> (f64, f64) {
    case.wave.regular().map_or((f64::NAN, f64::NAN), |w| {
        (
            w.length_m / case.hull.length_m,
            w.height_m() / case.hull.beam_m,
        )
    })
}

/// The calm study of one case: `planing calm`'s row at the case's own speed.
fn calm_case(job: &Job, s: &Settings) -> Result<CalmRow, String> {
    let case = &job.case;
    let settings = s.porpoising.with_march(case.numerics.duration_s);
    let rest = rest_attitude(case).map_err(|e| format!("hull at rest: {e}"))?;
    Ok(calm_row(
        &case_at_speed(case, case.speed_m_s),
        &rest.attitude,
        &settings,
        &s.particulars,
    ))
}

/// A wave case's calm counterpart: the calm condition depends on hull, speed, water, model and
/// numerics but not on the wave (its solver and march use calm water, `crate::equilibrium`), so
/// the wave, its ramp and the run's duration and stop are cleared. Cases with the same
/// counterpart share one calm condition, whichever shard they run in.
fn calm_case_of(case: &Case) -> Case {
    let mut c = case.clone();
    c.wave = crate::waves::Wave::Calm;
    let n = &mut c.numerics;
    n.ramp_s = 0.0;
    n.ramp_periods = 0.0;
    n.duration_s = 0.0;
    n.steady_cycles = 0;
    n.steady_tolerance = 0.0;
    n.output_every_steps = 0;
    n.output_interval_s = 0.0;
    c
}

fn calm_key(case: &Case) -> String {
    serde_json::to_string(&calm_case_of(case)).unwrap_or_default()
}

/// The wave study of one case from its calm condition: `planing rao`'s row for its wave.
fn wave_case(job: &Job, calm: CalmCondition) -> Result<RaoRow, String> {
    let case = &job.case;
    let clock = Instant::now();
    let result = run_case_with(case, calm).map_err(|e| e.to_string())?;
    let response = result
        .response
        .ok_or_else(|| "a wave run without a response".to_owned())?;
    let (l, h) = wave_ratios(case);
    Ok(RaoRow::from_response(
        l,
        h,
        &response,
        clock.elapsed().as_secs_f64(),
    ))
}

/// The CSV text of study rows (empty if they cannot be tabulated).
fn csv_of<T: Serialize>(rows: &[T]) -> String {
    Dataset::from_rows("case", rows)
        .and_then(|d| d.to_csv())
        .unwrap_or_default()
}

/// One record of sweep.csv.
fn record<T: Serialize>(
    prepared: &Prepared,
    job: &Job,
    status: PointStatus,
    reason: String,
    row: &T,
) -> Vec<String> {
    let text = csv_of(std::slice::from_ref(row));
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let study_header: Vec<String> = reader
        .headers()
        .map(|h| h.iter().map(str::to_owned).collect())
        .unwrap_or_default();
    let values: Vec<String> = reader
        .records()
        .next()
        .and_then(Result::ok)
        .map(|r| r.iter().map(str::to_owned).collect())
        .unwrap_or_default();
    let mut out = vec![job.index.to_string()];
    let design_values = prepared.settings.keys.iter().map(|k| lookup(&job.file, k));
    out.extend(design_values);
    out.push(status.as_str().to_owned());
    out.push(reason);
    out.extend(
        kept_study_columns(&study_header)
            .into_iter()
            .map(|i| values.get(i).cloned().unwrap_or_default()),
    );
    out
}

/// The value of a dotted key in a case file, as shown in sweep.csv.
fn lookup(file: &CaseFile, key: &str) -> String {
    let tree = toml::Value::try_from(file).ok();
    let mut node = tree.as_ref();
    for part in key.split('.') {
        node = node.and_then(|n| n.get(part));
    }
    node.map(display).unwrap_or_default()
}

/// The sweep's table as a typed dataset over `case_index` with the sweep's provenance (the base case
/// as TOML, the settings as JSON): sweep.nc and the Python bindings' sweep.
pub fn dataset(settings: &Settings, table: &Table) -> Dataset {
    let mut ds = table.dataset().typed().with_provenance("planing sweep");
    ds.attrs.extend([
        ("case".to_owned(), settings.base.to_toml()),
        ("keys".to_owned(), settings.keys.join(",")),
        (
            "sweep".to_owned(),
            serde_json::to_string(settings).unwrap_or_default(),
        ),
    ]);
    ds
}

/// Write sweep.csv (with `csv`), sweep.nc (with `netcdf`), sweep.json and the plot into `dir`
/// from the settings and the table. Returns the file names written.
pub fn write_results(
    dir: &Path,
    settings: &Settings,
    table: &Table,
    csv: bool,
    netcdf: bool,
) -> Result<Vec<String>, WriteError> {
    let mut files = Vec::new();
    if csv {
        write_dataset_csv(&dir.join(CSV_NAME), &table.dataset())?;
        files.push(CSV_NAME.to_owned());
    }
    if netcdf {
        write_netcdf(&dir.join(NC_NAME), &dataset(settings, table))?;
        files.push(NC_NAME.to_owned());
    }
    files.push(JSON_NAME.to_owned());
    let plotted = table.rows.len() <= MAX_PLOT_CASES;
    if plotted {
        plot(settings, table).write_svg_and_png(&dir.join(PLOT_STEM))?;
        files.push(format!("{PLOT_STEM}.svg"));
        files.push(format!("{PLOT_STEM}.png"));
    }
    #[derive(Serialize)]
    struct Json<'a> {
        settings: &'a Settings,
        failed: usize,
        plotted: bool,
        files: &'a [String],
    }
    write_json(
        &dir.join(JSON_NAME),
        &Json {
            settings,
            failed: table.failed(),
            plotted,
            files: &files,
        },
    )?;
    Ok(files)
}

/// Why result files could not be written.
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    #[error(transparent)]
    Output(#[from] OutputError),
    #[error(transparent)]
    Plot(#[from] PlotError),
    #[error(transparent)]
    Netcdf(#[from] NetcdfError),
}

/// The plot: one chart per chosen column against the `plot_x` key, one line per combination
/// of the other swept keys (in the order they first appear), points in ascending x.
pub fn plot(settings: &Settings, table: &Table) -> Panel {
    let col = |name: &str| table.header.iter().position(|h| h == name);
    let xi = col(&settings.plot_x).unwrap_or(1);
    // Keys with one value only are constants of the whole plot (named in the title), not lines.
    let varies = |i: usize| table.rows.iter().any(|r| r[i] != table.rows[0][i]);
    let others: Vec<usize> = settings
        .keys
        .iter()
        .filter(|k| **k != settings.plot_x)
        .filter_map(|k| col(k))
        .filter(|&i| varies(i))
        .collect();
    let constants: Vec<String> = settings
        .keys
        .iter()
        .filter(|k| **k != settings.plot_x)
        .filter_map(|k| col(k))
        .filter(|&i| !varies(i))
        .map(|i| format!("{} {}", table.header[i], table.rows[0][i]))
        .collect();
    let mut groups: Vec<(String, Vec<&Vec<String>>)> = Vec::new();
    for r in &table.rows {
        let label = others
            .iter()
            .map(|&i| format!("{} {}", table.header[i], r[i]))
            .collect::<Vec<_>>()
            .join(", ");
        match groups.iter_mut().find(|(l, _)| *l == label) {
            Some((_, g)) => g.push(r),
            None => groups.push((label, vec![r])),
        }
    }
    let num = |s: &str| s.parse::<f64>().unwrap_or(f64::NAN);
    let charts: Vec<Chart> = settings
        .plot_y
        .iter()
        .map(|y| {
            let yi = col(y).unwrap_or(0);
            let mut c = Chart::new(
                format!("{y} ({:?} study)", settings.study).to_lowercase(),
                settings.plot_x.clone(),
                y.clone(),
            );
            for (label, rows) in &groups {
                let mut pts: Vec<(f64, f64)> =
                    rows.iter().map(|r| (num(&r[xi]), num(&r[yi]))).collect();
                pts.sort_by(|a, b| a.0.total_cmp(&b.0));
                let label = if label.is_empty() {
                    settings.base.name.clone().unwrap_or_else(|| "case".into())
                } else {
                    label.clone()
                };
                c = c.line_markers(label, pts);
            }
            c
        })
        .collect();
    let columns = charts.len().clamp(1, 2);
    Panel::new(charts, columns).with_title(format!(
        "{}: {} cases over {}{}",
        settings.base.name.as_deref().unwrap_or("case"),
        table.rows.len(),
        settings.keys.join(", "),
        if constants.is_empty() {
            String::new()
        } else {
            format!("; {}", constants.join(", "))
        }
    ))
}

impl Job {
    /// The cost model's view of this case ([`super::slurm::CaseCost`]): its steps (an upper
    /// bound), right-hand-side evaluations per step of its integrator, and stations (Gauss:
    /// nodes per piece times at most 8 pieces).
    pub fn cost(&self, study: Study, porpoising: &PorpoisingSettings) -> CaseCost {
        let stages = match self.case.numerics.integrator {
            Scheme::Pce | Scheme::Pca => 2.0,
            Scheme::Rk4 => 4.0,
            Scheme::Rkm => 5.0,
            Scheme::Rkf => 6.0,
            Scheme::Dopri => 7.0,
        };
        let stations = match self.file.numerics.quadrature {
            QuadratureKind::Uniform => self.case.numerics.sections,
            QuadratureKind::Gauss => self.file.numerics.nodes_per_piece * 8,
        };
        CaseCost {
            steps: self.steps_upper_bound(study, porpoising),
            stages,
            stations: stations as f64,
        }
    }
}
