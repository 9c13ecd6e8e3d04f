//! Flight dynamics for propulsion-free formation control by differential drag.
//!
//! This crate is the physics and optimization core of dragfleet and does no I/O: it holds the
//! physical constants, the atmosphere, the spacecraft's drag description, the linear mean relative
//! dynamics of Falcone, Willis & Manchester (k1..k4), the fundamental limit
//! ΔΩ_f = k4 (Δθ_f + 2πℓ), and the n-satellite linear-programming planner solved with clarabel.
//!
//! Units are SI throughout (m, s, rad, kg); degrees and kilometres appear only in the
//! `*_deg` / `*_km` convenience accessors meant for the edges of the program.
//!
//! Vectors and rotations are [nalgebra]'s fixed-size types (`Vector3<f64>` positions and
//! velocities, `Rotation3<f64>` frame rotations); [`Vector3`] is re-exported so callers can build
//! a [`elements::CartesianState`] without depending on nalgebra themselves.

pub mod approach;
pub mod atmosphere;
pub mod constants;
pub mod decay;
pub mod eclipse;
pub mod elements;
pub mod estimation;
pub mod feasibility;
pub mod forces;
pub mod frames;
pub mod integrator;
pub mod mean_dynamics;
pub mod mean_elements;
pub mod mean_track;
pub mod monte_carlo;
pub mod planner;
pub mod propagator;
pub mod relative;
pub mod simulation;
pub mod solar_cycle;
pub mod spacecraft;
pub mod sun;
pub mod time;
pub mod timeline;

pub use atmosphere::{Atmosphere, AtmosphereError, ExponentialAtmosphere};
pub use feasibility::{MinimumManeuver, delta_raan_limit_rad, minimum_maneuver, nearest_l};
pub use mean_dynamics::{LinearCoefficients, ReferenceOrbit};
pub use nalgebra::Vector3;
pub use spacecraft::{Spacecraft, SpacecraftError};
