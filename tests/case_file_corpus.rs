//! The regression corpus. Every input that once broke case parsing, validation
//! or a run is kept in `tests/case_file_corpus/` with its expected verdict on its first line
//! (`# expect: parse error`, `# expect: invalid <field>`, `# expect: resolved` or
//! `# expect: run error`) and what it found on the second. Each must meet the case-file
//! contract (`case_file_common/contract.rs`) and end exactly as expected; a `run error` case must
//! also run to a named error, not a panic. Inputs libFuzzer saves as crashes
//! (`fuzz/artifacts/case_file/`) are added here the same way.

mod case_file_common;

use case_file_common::contract::{Verdict, check_text};
use planing::io::case::CaseFile;
use planing::run::run_case;
use std::path::{Path, PathBuf};

fn corpus() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/case_file_corpus");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    files
}

#[test]
fn every_corpus_input_ends_as_its_header_says() {
    let files = corpus();
    // The corpus holds the 13 inputs found so far; an empty directory must not pass silently.
    assert!(files.len() >= 13, "corpus has {} files", files.len());
    for path in files {
        let bytes = std::fs::read(&path).unwrap();
        let text = String::from_utf8_lossy(&bytes);
        let expect = text
            .lines()
            .next()
            .and_then(|l| l.strip_prefix("# expect: "))
            .unwrap_or_else(|| panic!("{}: no '# expect:' header", path.display()));
        let verdict = check_text(&text).unwrap_or_else(|v| panic!("{}: {v}", path.display()));
        let name = path.display();
        match (expect, &verdict) {
            ("parse error", Verdict::ParseError) | ("resolved", Verdict::Resolved) => {}
            ("run error", Verdict::Resolved) => {
                let case = CaseFile::parse(&text, &path).unwrap().resolve().unwrap();
                let e = run_case(&case).expect_err("a run error was expected");
                assert!(!e.to_string().is_empty(), "{name}: empty error");
            }
            (e, Verdict::Invalid(field)) if e.strip_prefix("invalid ") == Some(field) => {}
            (e, v) => panic!("{name}: expected {e}, got {v:?}"),
        }
    }
}
