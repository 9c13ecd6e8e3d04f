-- dragfleet schema (SQLite). Times are integer microseconds since 1970-01-01T00:00:00Z (UTC).
CREATE TABLE satellites (
    id               INTEGER PRIMARY KEY AUTOINCREMENT,
    name             TEXT    NOT NULL UNIQUE,
    norad_id         INTEGER UNIQUE,
    cospar_id        TEXT,
    mass_kg          REAL    NOT NULL,
    drag_coefficient REAL    NOT NULL,
    area_high_m2     REAL    NOT NULL,
    area_low_m2      REAL    NOT NULL,
    created_at_us    INTEGER NOT NULL,
    updated_at_us    INTEGER NOT NULL
);

CREATE TABLE tracking_records (
    id             INTEGER PRIMARY KEY AUTOINCREMENT,
    satellite_id   INTEGER NOT NULL REFERENCES satellites(id),
    format         TEXT    NOT NULL,
    source         TEXT,
    raw            TEXT    NOT NULL,
    raw_sha256     TEXT    NOT NULL UNIQUE,
    epoch_us       INTEGER NOT NULL,
    frame          TEXT    NOT NULL,
    mean_a_m       REAL    NOT NULL,
    mean_e         REAL    NOT NULL,
    mean_i_rad     REAL    NOT NULL,
    mean_raan_rad  REAL    NOT NULL,
    mean_theta_rad REAL    NOT NULL,
    received_at_us INTEGER NOT NULL
);
CREATE INDEX tracking_by_satellite_epoch ON tracking_records (satellite_id, epoch_us);

CREATE TABLE formations (
    id            INTEGER PRIMARY KEY AUTOINCREMENT,
    name          TEXT    NOT NULL UNIQUE,
    chief_id      INTEGER NOT NULL REFERENCES satellites(id),
    spec          TEXT    NOT NULL,
    created_at_us INTEGER NOT NULL,
    updated_at_us INTEGER NOT NULL
);
