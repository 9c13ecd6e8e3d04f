//! dragfleet: ground software for propulsion-free formation control by differential drag.
//! The binary's CLI, the HTTP API, storage and tracking ingest.

pub mod api;
pub mod cli;
pub mod config;
pub mod ingest;
pub mod plots;
pub mod scenario;
pub mod schedule;
pub mod scheduler;
pub mod server;
pub mod simulate;
pub mod storage;
pub mod time;
pub mod web;
