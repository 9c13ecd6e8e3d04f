//! Satellites: create, read, list, change.

use super::plans::check_u_bounds;
use super::{Context, OpsError};
use crate::model::actor::Actor;
use crate::model::satellite::{Satellite, SatelliteInput};

/// Register a satellite, as `actor`.
pub async fn create(ctx: &Context, input: SatelliteInput, actor: &Actor) -> Result<Satellite, OpsError> {
    let fields = input.validate()?;
    Ok(ctx
        .store
        .create_satellite(&fields, ctx.now(), actor.as_str())
        .await?)
}

/// Every satellite, by id.
pub async fn list(ctx: &Context) -> Result<Vec<Satellite>, OpsError> {
    Ok(ctx.store.list_satellites().await?)
}

/// One satellite, or `NotFound`.
pub async fn get(ctx: &Context, id: i64) -> Result<Satellite, OpsError> {
    ctx.satellite(id).await
}

/// Replace a satellite's fields, as `actor`. Its new drag ratios must still contain the bounds of
/// every formation it flies in.
pub async fn update(
    ctx: &Context,
    id: i64,
    input: SatelliteInput,
    actor: &Actor,
) -> Result<Satellite, OpsError> {
    let fields = input.validate()?;
    let current = get(ctx, id).await?;
    let changed = Satellite {
        fields: fields.clone(),
        ..current
    };
    for f in ctx.store.list_formations().await? {
        if f.spec.involves(id) {
            check_u_bounds(f.spec.u_min, f.spec.u_max, [&changed]).map_err(|_| {
                OpsError::invalid(
                    "area_low_m2",
                    format!(
                        "A_low/A_high = {:.4} is above formation {} ({})'s u_min = {}: the satellite could no longer fly its low-drag plans; change the formation first",
                        fields.area_ratio(),
                        f.spec.name,
                        f.id,
                        f.spec.u_min
                    ),
                )
            })?;
        }
    }
    Ok(ctx
        .store
        .update_satellite(id, &fields, ctx.now(), actor.as_str())
        .await?)
}
