//! The digital twin of the paper's scenario 1 beside a demo service on a fresh SQLite store.

use dragfleet::cli::{Scenario, demo_fleet};
use dragfleet::demo::DemoService;
use dragfleet::twin::{Faults, Twin, TwinSettings};
use flight_dynamics::propagator::DensityScale;

/// The paper's scenario 1 (the ISS line), as the demo flies it by default.
pub const SCENARIO_1: &str = include_str!("../../../scenarios/iss-line-4sat.toml");

/// A demo service, its twin of scenario 1 with these faults (and the true density this many
/// times the model's), and the store they share.
pub async fn scenario_1(
    faults: Faults,
    density: Option<f64>,
    settings: TwinSettings,
) -> (super::TestStore, DemoService, Twin) {
    scenario_1_with_areas(faults, density, Vec::new(), settings).await
}

/// The same, each satellite's true drag area `area_scales` times the one registered (chief
/// first; empty: all as registered).
pub async fn scenario_1_with_areas(
    faults: Faults,
    density: Option<f64>,
    area_scales: Vec<f64>,
    settings: TwinSettings,
) -> (super::TestStore, DemoService, Twin) {
    let db = super::sqlite().await;
    let mut fleet = demo_fleet(&Scenario::from_toml(SCENARIO_1).unwrap()).unwrap();
    if let Some(f) = density {
        fleet.density_scale = DensityScale::Constant(f);
    }
    fleet.area_scales = area_scales;
    let service = DemoService::start(db.store.clone(), &fleet.epoch, "127.0.0.1:0".parse().unwrap())
        .await
        .unwrap();
    let settings = TwinSettings { faults, ..settings };
    let twin = Twin::new(fleet, settings, service.sky_client(), service.operator_client()).unwrap();
    (db, service, twin)
}
