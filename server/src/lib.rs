//! dragfleet: ground software for propulsion-free formation control by differential drag.
//!
//! The layers, each calling only those below it:
//! - `api` (HTTP: extractors, routes, problem+json, the embedded dashboard), `cli` (commands)
//!   and `scheduler` (jobs) are the front ends; `server` wires `api` and `scheduler` together.
//! - `ops`: every operation (plan, command plans, ingest, drift, views), over a `Context`.
//! - `storage` (the trait, SQLite and PostgreSQL) and `ingest` (tracking formats → states).
//! - `model`: the domain types, validated and serializable; `metrics`, `config`.
//! - `flight_dynamics` (its own crate): the physics and the planner, no I/O.
//!
//! `server/tests/layering.rs` holds the layers to this and the module graph free of cycles.

pub mod api;
pub mod cli;
pub mod config;
pub mod demo;
pub mod ingest;
pub mod metrics;
pub mod model;
pub mod ops;
pub mod scheduler;
pub mod server;
pub mod storage;
pub mod twin;
