//! dragfleet's fuzz targets: each AFL++ binary in `src/bin/` feeds its input to one upload
//! format's entry point and holds the result to the properties in [`properties`], which
//! `server/tests/fuzz_corpus.rs` also includes so that plain `cargo test` replays the corpus.

pub mod properties;
