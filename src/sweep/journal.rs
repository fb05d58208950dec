//! The sweep journal: JSON lines, one finished run per line, appended under a lock with one
//! write per line and flushed, so a kill leaves at most one partial last line. Resuming cuts
//! such a line off before appending, so the next record starts on a line of its own. Floats
//! are written shortest-round-trip and read back exactly (serde_json's `float_roundtrip`), so
//! a result taken from the journal is bit for bit the one that was computed.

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
        if resume {
            drop_partial_last_line(path).map_err(err)?;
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

/// Cut a partial last line (no final newline: a write cut short by a kill) off the journal.
fn drop_partial_last_line(path: &Path) -> std::io::Result<()> {
    let bytes = match std::fs::read(path) {
        Ok(b) => b,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(e),
    };
    if bytes.last().is_none_or(|&b| b == b'\n') {
        return Ok(());
    }
    let keep = bytes.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
    OpenOptions::new()
        .write(true)
        .open(path)?
        .set_len(keep as u64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_finite_f64_comes_back_bit_for_bit() {
        // Without float_roundtrip serde_json reads some values one ulp off (seen here:
        // -2.358926019980477e-43), which would make a resumed sweep's file differ from an
        // uninterrupted one's. 200 000 bit patterns from splitmix64 (all exponents alike).
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("j.jsonl");
        let j = Journal::open(&path, false).unwrap();
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = || {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        };
        let values: Vec<f64> = (0..200_000)
            .map(|_| f64::from_bits(next()))
            .filter(|v| v.is_finite())
            .collect();
        for (i, chunk) in values.chunks(100).enumerate() {
            j.append(&i.to_string(), &Outcome::Done(chunk.to_vec()))
                .unwrap();
        }
        let back: HashMap<String, Outcome<Vec<f64>>> = j.finished().unwrap();
        for (i, chunk) in values.chunks(100).enumerate() {
            let Some(Outcome::Done(b)) = back.get(&i.to_string()) else {
                panic!("record {i} lost");
            };
            for (x, y) in chunk.iter().zip(b) {
                assert_eq!(x.to_bits(), y.to_bits(), "{x:e} came back as {y:e}");
            }
        }
    }

    #[test]
    fn resume_cuts_a_partial_last_line_so_the_next_record_is_kept() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("j.jsonl");
        let j = Journal::open(&path, false).unwrap();
        j.append("a", &Outcome::Done(1u32)).unwrap();
        drop(j);
        // A kill in the middle of the second record's write.
        let mut f = OpenOptions::new().append(true).open(&path).unwrap();
        f.write_all(br#"{"key":"b","outc"#).unwrap();
        drop(f);
        let j = Journal::open(&path, true).unwrap();
        j.append("c", &Outcome::Done(3u32)).unwrap();
        let done: HashMap<String, Outcome<u32>> = j.finished().unwrap();
        assert_eq!(done.len(), 2, "{done:?}");
        assert_eq!(done["a"], Outcome::Done(1));
        assert_eq!(done["c"], Outcome::Done(3));
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(text.lines().count(), 2, "{text}");
    }
}
