//! A short fuzz run in plain `cargo test`: every input the fuzzers kept (`fuzz/corpus/<target>/`),
//! the seeds they started from (`fuzz/seeds/<target>/`) and every crash they found and we fixed
//! (`fuzz/regressions/<target>/`) is fed again to its upload format's entry point, then a few
//! thousand inputs mutated from them by a seeded PRNG
//! (bit flips, byte inserts and deletions, splices of two corpus files, numbers swapped for
//! extreme ones), each held to the properties in `fuzz/src/properties.rs` (included here, so the
//! fuzzers and this test assert the same thing): no panic, every accepted record finite and
//! physically possible and re-checkable, every refusal located and its field named.

#[path = "../../fuzz/src/properties.rs"]
mod properties;

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};

use properties::Target;

/// Mutated inputs per target: with the corpus replay, the whole file runs in a few seconds.
const MUTATIONS: usize = 3000;

fn dir(kind: &str, target: Target) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../fuzz")
        .join(kind)
        .join(target.name())
}

/// The files of `fuzz/<kind>/<target>/`, sorted by name (none if the folder is absent).
fn files(kind: &str, target: Target) -> Vec<(String, Vec<u8>)> {
    let Ok(entries) = std::fs::read_dir(dir(kind, target)) else {
        return Vec::new();
    };
    let mut out: Vec<(String, Vec<u8>)> = entries
        .filter_map(Result::ok)
        .filter(|e| e.path().is_file())
        .filter(|e| !e.file_name().to_string_lossy().starts_with('.'))
        .filter_map(|e| {
            let bytes = std::fs::read(e.path()).ok()?;
            Some((e.file_name().to_string_lossy().into_owned(), bytes))
        })
        .collect();
    out.sort();
    out
}

/// Run one input, turning a failed property into a message that shows the input; the records
/// it accepted.
fn run(target: Target, what: &str, data: &[u8]) -> Result<usize, String> {
    catch_unwind(AssertUnwindSafe(|| properties::check(target, data))).map_err(|panic| {
        let why = panic
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| panic.downcast_ref::<&str>().map(|s| (*s).to_owned()))
            .unwrap_or_default();
        format!(
            "{}: {what}: {why}\ninput: {:?}",
            target.name(),
            String::from_utf8_lossy(data)
        )
    })
}

/// SplitMix64: a small seeded PRNG, so that every run mutates the same way.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in 0..n (n > 0).
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// Text that parsers treat specially: numbers at the edges of f64 and i64, separators, tags.
const TOKENS: [&[u8]; 24] = [
    b"nan",
    b"NaN",
    b"inf",
    b"-inf",
    b"1e308",
    b"-1e308",
    b"1e-320",
    b"-0",
    b"0",
    b"1.0",
    b"99999999999999999999",
    b"-9223372036854775808",
    b"\n",
    b"\r\n",
    b" = ",
    b"=",
    b"<",
    b"</",
    b">",
    b"\"",
    b"[",
    b"]",
    b"{",
    b"\xF0\x9F\x9B\xB0",
];

/// One mutation of `base`, drawing splice material from `pool`.
fn mutate(rng: &mut Rng, base: &[u8], pool: &[Vec<u8>]) -> Vec<u8> {
    let mut d = base.to_vec();
    for _ in 0..=rng.below(4) {
        let len = d.len();
        match rng.below(8) {
            0 if len > 0 => {
                let i = rng.below(len);
                d[i] ^= 1 << rng.below(8);
            }
            1 if len > 0 => {
                let i = rng.below(len);
                d[i] = rng.next() as u8;
            }
            2 => {
                let t = TOKENS[rng.below(TOKENS.len())];
                let i = rng.below(len + 1);
                d.splice(i..i, t.iter().copied());
            }
            3 if len > 0 => {
                let i = rng.below(len);
                let n = rng.below((len - i).min(64) + 1);
                d.drain(i..i + n);
            }
            4 if len > 0 => {
                // Duplicate a span (repetition finds super-linear work and state-machine bugs).
                let i = rng.below(len);
                let n = rng.below((len - i).min(256) + 1);
                let span: Vec<u8> = d[i..i + n].to_vec();
                d.splice(i..i, span);
            }
            5 if !pool.is_empty() => {
                // Splice: our head, another input's tail.
                let other = &pool[rng.below(pool.len())];
                let (i, j) = (rng.below(len + 1), rng.below(other.len() + 1));
                d.truncate(i);
                d.extend_from_slice(&other[j..]);
            }
            6 => {
                // Replace a number with an extreme one.
                let starts: Vec<usize> = (0..len)
                    .filter(|&i| d[i].is_ascii_digit() && (i == 0 || !d[i - 1].is_ascii_digit()))
                    .collect();
                if !starts.is_empty() {
                    let s = starts[rng.below(starts.len())];
                    let e = (s..len)
                        .find(|&i| !(d[i].is_ascii_digit() || d[i] == b'.'))
                        .unwrap_or(len);
                    let t = TOKENS[rng.below(12)];
                    d.splice(s..e, t.iter().copied());
                }
            }
            _ => {
                // Drop a whole line.
                let lines: Vec<usize> = (0..len).filter(|&i| d[i] == b'\n').collect();
                if lines.len() >= 2 {
                    let k = rng.below(lines.len() - 1);
                    d.drain(lines[k]..lines[k + 1]);
                }
            }
        }
    }
    d
}

/// The seeds (real samples), the corpus and the reproducers of `target`.
fn corpus_and_regressions(target: Target) -> Vec<(String, Vec<u8>)> {
    let mut all: Vec<(String, Vec<u8>)> = files("seeds", target)
        .into_iter()
        .map(|(n, b)| (format!("seed {n}"), b))
        .collect();
    all.extend(files("corpus", target));
    all.extend(
        files("regressions", target)
            .into_iter()
            .map(|(n, b)| (format!("regression {n}"), b)),
    );
    all
}

/// Replay every kept input of `target` (some of which it must accept), then `MUTATIONS`
/// mutants of them.
fn fuzz_briefly(target: Target) {
    let inputs = corpus_and_regressions(target);
    assert!(
        !inputs.is_empty(),
        "{}: no corpus in {}",
        target.name(),
        dir("corpus", target).display()
    );
    let mut failures = Vec::new();
    let mut accepted = 0;
    for (name, data) in &inputs {
        match run(target, name, data) {
            Ok(n) => accepted += n,
            Err(e) => failures.push(e),
        }
    }
    // Else the accepted records' properties would be vacuous.
    assert!(
        accepted > 0,
        "{}: no seed or corpus input is accepted",
        target.name()
    );
    let pool: Vec<Vec<u8>> = inputs.iter().map(|(_, d)| d.clone()).collect();
    // One seed per target, fixed: the same mutants in every run.
    let mut rng = Rng(0x00D2_A6F1_EE70_0000 ^ ((target as u64) << 32));
    for k in 0..MUTATIONS {
        let base = &pool[rng.below(pool.len())];
        let m = mutate(&mut rng, base, &pool);
        if let Err(e) = run(target, &format!("mutant {k}"), &m) {
            failures.push(e);
        }
    }
    assert!(
        failures.is_empty(),
        "{} of the inputs broke a property:\n{}",
        failures.len(),
        failures.iter().take(5).cloned().collect::<Vec<_>>().join("\n\n")
    );
}

#[test]
fn every_target_has_a_committed_corpus() {
    for target in Target::ALL {
        assert!(
            !files("corpus", target).is_empty(),
            "fuzz/corpus/{} is empty or missing",
            target.name()
        );
    }
}

#[test]
fn tle_corpus_and_its_mutants_keep_the_properties() {
    fuzz_briefly(Target::Tle);
}

#[test]
fn omm_json_corpus_and_its_mutants_keep_the_properties() {
    fuzz_briefly(Target::OmmJson);
}

#[test]
fn omm_kvn_corpus_and_its_mutants_keep_the_properties() {
    fuzz_briefly(Target::OmmKvn);
}

#[test]
fn omm_xml_corpus_and_its_mutants_keep_the_properties() {
    fuzz_briefly(Target::OmmXml);
}

#[test]
fn oem_corpus_and_its_mutants_keep_the_properties() {
    fuzz_briefly(Target::Oem);
}

#[test]
fn gps_json_corpus_and_its_mutants_keep_the_properties() {
    fuzz_briefly(Target::Gps);
}

#[test]
fn scenario_toml_corpus_and_its_mutants_keep_the_properties() {
    fuzz_briefly(Target::Scenario);
}
