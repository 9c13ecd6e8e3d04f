//! The SQLite and PostgreSQL implementations. Both run the same SQL (written with `$n`
//! placeholders, rewritten to SQLite's `?n`), so one macro expands one implementation per backend.

use std::str::FromStr;

use async_trait::async_trait;
use sqlx::Row;
use sqlx::postgres::{PgPool, PgPoolOptions};
use sqlx::sqlite::{
    SqliteConnectOptions, SqliteJournalMode, SqlitePool, SqlitePoolOptions, SqliteSynchronous,
};

use super::{
    Formation, InsertOutcome, NewTrackingRecord, Satellite, SatelliteFields, Storage, StoreError,
    StoredMeanElements, StoredPlan, TrackingRecord,
};

/// SQLite, the embedded default.
#[derive(Debug, Clone)]
pub struct SqliteStore {
    pool: SqlitePool,
}

/// PostgreSQL.
#[derive(Debug, Clone)]
pub struct PostgresStore {
    pool: PgPool,
}

impl SqliteStore {
    /// Open (creating the file if missing) a SQLite database: `sqlite://path`, `sqlite::memory:`
    /// or a plain path.
    pub async fn connect(url: &str) -> Result<Self, StoreError> {
        let url = if url.starts_with("sqlite:") {
            url.to_owned()
        } else {
            format!("sqlite://{url}")
        };
        let opts = SqliteConnectOptions::from_str(&url)?
            .create_if_missing(true)
            .foreign_keys(true)
            .journal_mode(SqliteJournalMode::Wal)
            .synchronous(SqliteSynchronous::Normal)
            .busy_timeout(std::time::Duration::from_secs(5));
        // An in-memory database lives per connection: keep exactly one.
        let max = if url.contains(":memory:") { 1 } else { 8 };
        let pool = SqlitePoolOptions::new()
            .max_connections(max)
            .connect_with(opts)
            .await?;
        Ok(Self { pool })
    }
}

impl PostgresStore {
    /// Connect to PostgreSQL.
    pub async fn connect(url: &str) -> Result<Self, StoreError> {
        let pool = PgPoolOptions::new().max_connections(10).connect(url).await?;
        Ok(Self { pool })
    }

    /// The pool (tests use it to reset their schema).
    #[must_use]
    pub fn pool(&self) -> &PgPool {
        &self.pool
    }
}

fn sqlite_sql(sql: &str) -> String {
    sql.replace('$', "?")
}

fn pg_sql(sql: &str) -> String {
    sql.to_owned()
}

fn map_write(e: sqlx::Error, what: &str) -> StoreError {
    match &e {
        sqlx::Error::Database(d) if d.is_unique_violation() => {
            StoreError::Conflict(format!("{what} already exists"))
        }
        sqlx::Error::Database(d) if d.is_foreign_key_violation() => {
            StoreError::NotFound(format!("{what} refers to a satellite that does not exist"))
        }
        _ => StoreError::Backend(e),
    }
}

const SAT_COLS: &str = "id, name, norad_id, cospar_id, mass_kg, drag_coefficient, area_high_m2, area_low_m2, created_at_us, updated_at_us";
const TRK_COLS: &str = "id, satellite_id, format, source, raw, raw_sha256, epoch_us, frame, mean_a_m, mean_e, mean_i_rad, mean_raan_rad, mean_theta_rad, received_at_us";
const FRM_COLS: &str = "id, name, chief_id, spec, created_at_us, updated_at_us";
const PLAN_COLS: &str = "id, formation_id, created_at_us, epoch_us, status, input, result";

macro_rules! impl_storage {
    ($store:ty, $row:ty, $sql:ident, $backend:literal, $migrations:literal) => {
        impl $store {
            fn satellite(r: &$row) -> Result<Satellite, sqlx::Error> {
                Ok(Satellite {
                    id: r.try_get("id")?,
                    fields: SatelliteFields {
                        name: r.try_get("name")?,
                        norad_id: r.try_get("norad_id")?,
                        cospar_id: r.try_get("cospar_id")?,
                        mass_kg: r.try_get("mass_kg")?,
                        drag_coefficient: r.try_get("drag_coefficient")?,
                        area_high_m2: r.try_get("area_high_m2")?,
                        area_low_m2: r.try_get("area_low_m2")?,
                    },
                    created_at_us: r.try_get("created_at_us")?,
                    updated_at_us: r.try_get("updated_at_us")?,
                })
            }

            fn tracking(r: &$row) -> Result<TrackingRecord, sqlx::Error> {
                Ok(TrackingRecord {
                    id: r.try_get("id")?,
                    record: NewTrackingRecord {
                        satellite_id: r.try_get("satellite_id")?,
                        format: r.try_get("format")?,
                        source: r.try_get("source")?,
                        raw: r.try_get("raw")?,
                        raw_sha256: r.try_get("raw_sha256")?,
                        epoch_us: r.try_get("epoch_us")?,
                        frame: r.try_get("frame")?,
                        mean: StoredMeanElements {
                            a_m: r.try_get("mean_a_m")?,
                            e: r.try_get("mean_e")?,
                            i_rad: r.try_get("mean_i_rad")?,
                            raan_rad: r.try_get("mean_raan_rad")?,
                            theta_rad: r.try_get("mean_theta_rad")?,
                        },
                    },
                    received_at_us: r.try_get("received_at_us")?,
                })
            }

            fn formation(r: &$row) -> Result<Formation, sqlx::Error> {
                Ok(Formation {
                    id: r.try_get("id")?,
                    name: r.try_get("name")?,
                    chief_id: r.try_get("chief_id")?,
                    spec: r.try_get("spec")?,
                    created_at_us: r.try_get("created_at_us")?,
                    updated_at_us: r.try_get("updated_at_us")?,
                })
            }

            fn plan(r: &$row) -> Result<StoredPlan, sqlx::Error> {
                Ok(StoredPlan {
                    id: r.try_get("id")?,
                    formation_id: r.try_get("formation_id")?,
                    created_at_us: r.try_get("created_at_us")?,
                    epoch_us: r.try_get("epoch_us")?,
                    status: r.try_get("status")?,
                    input: r.try_get("input")?,
                    result: r.try_get("result")?,
                })
            }

            async fn satellite_where(&self, clause: &str, bind: SatKey<'_>) -> Result<Option<Satellite>, StoreError> {
                let sql = $sql(&format!("SELECT {SAT_COLS} FROM satellites WHERE {clause}"));
                let q = sqlx::query(&sql);
                let q = match bind {
                    SatKey::Int(v) => q.bind(v),
                    SatKey::Text(v) => q.bind(v),
                };
                let row = q.fetch_optional(&self.pool).await?;
                Ok(row.as_ref().map(Self::satellite).transpose()?)
            }
        }

        #[async_trait]
        impl Storage for $store {
            fn backend(&self) -> &'static str {
                $backend
            }

            async fn ping(&self) -> Result<(), StoreError> {
                sqlx::query("SELECT 1").execute(&self.pool).await?;
                Ok(())
            }

            async fn migrate(&self) -> Result<(), StoreError> {
                sqlx::migrate!($migrations).run(&self.pool).await?;
                Ok(())
            }

            async fn create_satellite(&self, s: &SatelliteFields, now_us: i64) -> Result<Satellite, StoreError> {
                let sql = $sql(&format!(
                    "INSERT INTO satellites (name, norad_id, cospar_id, mass_kg, drag_coefficient, area_high_m2, area_low_m2, created_at_us, updated_at_us) \
                     VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $8) RETURNING {SAT_COLS}"
                ));
                let row = bind_satellite(sqlx::query(&sql), s)
                    .bind(now_us)
                    .fetch_one(&self.pool)
                    .await
                    .map_err(|e| map_write(e, "a satellite with this name or catalog number"))?;
                Ok(Self::satellite(&row)?)
            }

            async fn list_satellites(&self) -> Result<Vec<Satellite>, StoreError> {
                let sql = format!("SELECT {SAT_COLS} FROM satellites ORDER BY id");
                let rows = sqlx::query(&sql).fetch_all(&self.pool).await?;
                Ok(rows.iter().map(Self::satellite).collect::<Result<_, _>>()?)
            }

            async fn get_satellite(&self, id: i64) -> Result<Option<Satellite>, StoreError> {
                self.satellite_where("id = $1", SatKey::Int(id)).await
            }

            async fn update_satellite(&self, id: i64, s: &SatelliteFields, now_us: i64) -> Result<Satellite, StoreError> {
                let sql = $sql(&format!(
                    "UPDATE satellites SET name = $1, norad_id = $2, cospar_id = $3, mass_kg = $4, drag_coefficient = $5, \
                     area_high_m2 = $6, area_low_m2 = $7, updated_at_us = $8 WHERE id = $9 RETURNING {SAT_COLS}"
                ));
                let row = bind_satellite(sqlx::query(&sql), s)
                    .bind(now_us)
                    .bind(id)
                    .fetch_optional(&self.pool)
                    .await
                    .map_err(|e| map_write(e, "a satellite with this name or catalog number"))?;
                let row = row.ok_or_else(|| StoreError::NotFound(format!("satellite {id} does not exist")))?;
                Ok(Self::satellite(&row)?)
            }

            async fn satellite_by_norad(&self, norad_id: i64) -> Result<Option<Satellite>, StoreError> {
                self.satellite_where("norad_id = $1", SatKey::Int(norad_id)).await
            }

            async fn satellite_by_name(&self, name: &str) -> Result<Option<Satellite>, StoreError> {
                self.satellite_where("name = $1", SatKey::Text(name)).await
            }

            async fn insert_tracking(
                &self,
                records: &[NewTrackingRecord],
                now_us: i64,
            ) -> Result<Vec<InsertOutcome>, StoreError> {
                let insert = $sql(
                    "INSERT INTO tracking_records (satellite_id, format, source, raw, raw_sha256, epoch_us, frame, \
                     mean_a_m, mean_e, mean_i_rad, mean_raan_rad, mean_theta_rad, received_at_us) \
                     VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13) \
                     ON CONFLICT (raw_sha256) DO NOTHING RETURNING id",
                );
                let existing = $sql("SELECT id FROM tracking_records WHERE raw_sha256 = $1");
                let mut tx = self.pool.begin().await?;
                let mut out = Vec::with_capacity(records.len());
                for r in records {
                    let row = sqlx::query(&insert)
                        .bind(r.satellite_id)
                        .bind(&r.format)
                        .bind(&r.source)
                        .bind(&r.raw)
                        .bind(&r.raw_sha256)
                        .bind(r.epoch_us)
                        .bind(&r.frame)
                        .bind(r.mean.a_m)
                        .bind(r.mean.e)
                        .bind(r.mean.i_rad)
                        .bind(r.mean.raan_rad)
                        .bind(r.mean.theta_rad)
                        .bind(now_us)
                        .fetch_optional(&mut *tx)
                        .await
                        .map_err(|e| map_write(e, "a tracking record"))?;
                    out.push(match row {
                        Some(row) => InsertOutcome::Inserted(row.try_get("id")?),
                        None => {
                            let row = sqlx::query(&existing).bind(&r.raw_sha256).fetch_one(&mut *tx).await?;
                            InsertOutcome::Duplicate(row.try_get("id")?)
                        }
                    });
                }
                tx.commit().await?;
                Ok(out)
            }

            async fn tracking_between(
                &self,
                satellite_id: i64,
                from_us: i64,
                to_us: i64,
            ) -> Result<Vec<TrackingRecord>, StoreError> {
                let sql = $sql(&format!(
                    "SELECT {TRK_COLS} FROM tracking_records WHERE satellite_id = $1 AND epoch_us >= $2 AND epoch_us <= $3 \
                     ORDER BY epoch_us, id"
                ));
                let rows =
                    sqlx::query(&sql).bind(satellite_id).bind(from_us).bind(to_us).fetch_all(&self.pool).await?;
                Ok(rows.iter().map(Self::tracking).collect::<Result<_, _>>()?)
            }

            async fn latest_tracking(&self, satellite_id: i64) -> Result<Option<TrackingRecord>, StoreError> {
                let sql = $sql(&format!(
                    "SELECT {TRK_COLS} FROM tracking_records WHERE satellite_id = $1 ORDER BY epoch_us DESC, id DESC LIMIT 1"
                ));
                let row = sqlx::query(&sql).bind(satellite_id).fetch_optional(&self.pool).await?;
                Ok(row.as_ref().map(Self::tracking).transpose()?)
            }

            async fn create_formation(
                &self,
                name: &str,
                chief_id: i64,
                spec: &str,
                now_us: i64,
            ) -> Result<Formation, StoreError> {
                let sql = $sql(&format!(
                    "INSERT INTO formations (name, chief_id, spec, created_at_us, updated_at_us) VALUES ($1, $2, $3, $4, $4) \
                     RETURNING {FRM_COLS}"
                ));
                let row = sqlx::query(&sql)
                    .bind(name)
                    .bind(chief_id)
                    .bind(spec)
                    .bind(now_us)
                    .fetch_one(&self.pool)
                    .await
                    .map_err(|e| map_write(e, "a formation with this name"))?;
                Ok(Self::formation(&row)?)
            }

            async fn list_formations(&self) -> Result<Vec<Formation>, StoreError> {
                let sql = format!("SELECT {FRM_COLS} FROM formations ORDER BY id");
                let rows = sqlx::query(&sql).fetch_all(&self.pool).await?;
                Ok(rows.iter().map(Self::formation).collect::<Result<_, _>>()?)
            }

            async fn get_formation(&self, id: i64) -> Result<Option<Formation>, StoreError> {
                let sql = $sql(&format!("SELECT {FRM_COLS} FROM formations WHERE id = $1"));
                let row = sqlx::query(&sql).bind(id).fetch_optional(&self.pool).await?;
                Ok(row.as_ref().map(Self::formation).transpose()?)
            }

            async fn update_formation(
                &self,
                id: i64,
                name: &str,
                chief_id: i64,
                spec: &str,
                now_us: i64,
            ) -> Result<Formation, StoreError> {
                let sql = $sql(&format!(
                    "UPDATE formations SET name = $1, chief_id = $2, spec = $3, updated_at_us = $4 WHERE id = $5 RETURNING {FRM_COLS}"
                ));
                let row = sqlx::query(&sql)
                    .bind(name)
                    .bind(chief_id)
                    .bind(spec)
                    .bind(now_us)
                    .bind(id)
                    .fetch_optional(&self.pool)
                    .await
                    .map_err(|e| map_write(e, "a formation with this name"))?;
                let row = row.ok_or_else(|| StoreError::NotFound(format!("formation {id} does not exist")))?;
                Ok(Self::formation(&row)?)
            }

            async fn create_plan(&self, p: &StoredPlan) -> Result<StoredPlan, StoreError> {
                let sql = $sql(&format!(
                    "INSERT INTO plans (formation_id, created_at_us, epoch_us, status, input, result) \
                     VALUES ($1, $2, $3, $4, $5, $6) RETURNING {PLAN_COLS}"
                ));
                let row = sqlx::query(&sql)
                    .bind(p.formation_id)
                    .bind(p.created_at_us)
                    .bind(p.epoch_us)
                    .bind(&p.status)
                    .bind(&p.input)
                    .bind(&p.result)
                    .fetch_one(&self.pool)
                    .await
                    .map_err(|e| map_write(e, "a plan"))?;
                Ok(Self::plan(&row)?)
            }

            async fn list_plans(&self, formation_id: i64) -> Result<Vec<StoredPlan>, StoreError> {
                let sql = $sql(&format!("SELECT {PLAN_COLS} FROM plans WHERE formation_id = $1 ORDER BY id DESC"));
                let rows = sqlx::query(&sql).bind(formation_id).fetch_all(&self.pool).await?;
                Ok(rows.iter().map(Self::plan).collect::<Result<_, _>>()?)
            }

            async fn get_plan(&self, id: i64) -> Result<Option<StoredPlan>, StoreError> {
                let sql = $sql(&format!("SELECT {PLAN_COLS} FROM plans WHERE id = $1"));
                let row = sqlx::query(&sql).bind(id).fetch_optional(&self.pool).await?;
                Ok(row.as_ref().map(Self::plan).transpose()?)
            }
        }
    };
}

/// Bind a satellite's fields as $1..$7 (name, norad_id, cospar_id, mass, C_d, areas).
fn bind_satellite<'q, DB: sqlx::Database>(
    q: sqlx::query::Query<'q, DB, <DB as sqlx::Database>::Arguments<'q>>,
    s: &'q SatelliteFields,
) -> sqlx::query::Query<'q, DB, <DB as sqlx::Database>::Arguments<'q>>
where
    String: sqlx::Encode<'q, DB> + sqlx::Type<DB>,
    Option<String>: sqlx::Encode<'q, DB> + sqlx::Type<DB>,
    Option<i64>: sqlx::Encode<'q, DB> + sqlx::Type<DB>,
    f64: sqlx::Encode<'q, DB> + sqlx::Type<DB>,
{
    q.bind(&s.name)
        .bind(s.norad_id)
        .bind(&s.cospar_id)
        .bind(s.mass_kg)
        .bind(s.drag_coefficient)
        .bind(s.area_high_m2)
        .bind(s.area_low_m2)
}

/// A satellite lookup key.
enum SatKey<'a> {
    Int(i64),
    Text(&'a str),
}

impl_storage!(
    SqliteStore,
    sqlx::sqlite::SqliteRow,
    sqlite_sql,
    "sqlite",
    "../migrations/sqlite"
);
impl_storage!(
    PostgresStore,
    sqlx::postgres::PgRow,
    pg_sql,
    "postgres",
    "../migrations/postgres"
);
