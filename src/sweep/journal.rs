//! The sweep journal: JSON lines, one finished run per line, appended under a lock with one
//! write per line and flushed, so a kill leaves at most one partial last line.

use super::{Outcome, SweepError};
use serde::Serialize;
use serde::de::DeserializeOwned;
use std::collections::HashMap;
use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// An open journal.
pub struct Journal {
    path: PathBuf,
    file: Mutex<File>,
}

#[derive(serde::Deserialize)]
struct Record<T> {
    key: String,
    outcome: Outcome<T>,
}

#[derive(Serialize)]
struct RecordRef<'a, T> {
    key: &'a str,
    outcome: &'a Outcome<T>,
}

impl Journal {
    /// Open for appending (`resume`) or start it afresh.
    pub fn open(path: &Path, resume: bool) -> Result<Self, SweepError> {
        let err = |e: std::io::Error| SweepError::Journal {
            path: path.display().to_string(),
            message: e.to_string(),
        };
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(err)?;
        }
        let file = if resume {
            OpenOptions::new()
                .create(true)
                .append(true)
                .open(path)
                .map_err(err)?
        } else {
            File::create(path).map_err(err)?
        };
        Ok(Self {
            path: path.to_owned(),
            file: Mutex::new(file),
        })
    }

    /// Append one finished run.
    pub fn append<T: Serialize>(&self, key: &str, outcome: &Outcome<T>) -> std::io::Result<()> {
        let mut line =
            serde_json::to_string(&RecordRef { key, outcome }).map_err(std::io::Error::other)?;
        line.push('\n');
        let mut f = self.file.lock().unwrap_or_else(|p| p.into_inner());
        f.write_all(line.as_bytes())?;
        f.flush()
    }

    /// Every complete record in the journal, by key (the last one wins).
    pub fn finished<T: DeserializeOwned>(&self) -> Result<HashMap<String, Outcome<T>>, SweepError> {
        let text = std::fs::read_to_string(&self.path).map_err(|e| SweepError::Journal {
            path: self.path.display().to_string(),
            message: e.to_string(),
        })?;
        Ok(text
            .lines()
            .filter_map(|l| serde_json::from_str::<Record<T>>(l).ok())
            .map(|r| (r.key, r.outcome))
            .collect())
    }
}
