//! Satellites: create, read, list, change.

use super::{Context, OpsError};
use crate::model::satellite::{Satellite, SatelliteInput};

/// Register a satellite.
pub async fn create(ctx: &Context, input: SatelliteInput) -> Result<Satellite, OpsError> {
    let fields = input.validate()?;
    Ok(ctx.store.create_satellite(&fields, ctx.now()).await?)
}

/// Every satellite, by id.
pub async fn list(ctx: &Context) -> Result<Vec<Satellite>, OpsError> {
    Ok(ctx.store.list_satellites().await?)
}

/// One satellite, or `NotFound`.
pub async fn get(ctx: &Context, id: i64) -> Result<Satellite, OpsError> {
    ctx.store
        .get_satellite(id)
        .await?
        .ok_or_else(|| OpsError::NotFound(format!("satellite {id} does not exist")))
}

/// Replace a satellite's fields.
pub async fn update(ctx: &Context, id: i64, input: SatelliteInput) -> Result<Satellite, OpsError> {
    let fields = input.validate()?;
    Ok(ctx.store.update_satellite(id, &fields, ctx.now()).await?)
}
