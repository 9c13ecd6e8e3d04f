-- dragfleet schema (PostgreSQL). Times are integer microseconds since 1970-01-01T00:00:00Z (UTC).
CREATE TABLE satellites (
    id               BIGSERIAL PRIMARY KEY,
    name             TEXT    NOT NULL UNIQUE,
    norad_id         BIGINT  UNIQUE,
    cospar_id        TEXT,
    mass_kg          DOUBLE PRECISION NOT NULL,
    drag_coefficient DOUBLE PRECISION NOT NULL,
    area_high_m2     DOUBLE PRECISION NOT NULL,
    area_low_m2      DOUBLE PRECISION NOT NULL,
    created_at_us    BIGINT  NOT NULL,
    updated_at_us    BIGINT  NOT NULL
);

CREATE TABLE tracking_records (
    id             BIGSERIAL PRIMARY KEY,
    satellite_id   BIGINT  NOT NULL REFERENCES satellites(id),
    format         TEXT    NOT NULL,
    source         TEXT,
    raw            TEXT    NOT NULL,
    raw_sha256     TEXT    NOT NULL UNIQUE,
    epoch_us       BIGINT  NOT NULL,
    frame          TEXT    NOT NULL,
    mean_a_m       DOUBLE PRECISION NOT NULL,
    mean_e         DOUBLE PRECISION NOT NULL,
    mean_i_rad     DOUBLE PRECISION NOT NULL,
    mean_raan_rad  DOUBLE PRECISION NOT NULL,
    mean_theta_rad DOUBLE PRECISION NOT NULL,
    received_at_us BIGINT  NOT NULL
);
CREATE INDEX tracking_by_satellite_epoch ON tracking_records (satellite_id, epoch_us);

CREATE TABLE formations (
    id            BIGSERIAL PRIMARY KEY,
    name          TEXT    NOT NULL UNIQUE,
    chief_id      BIGINT  NOT NULL REFERENCES satellites(id),
    spec          TEXT    NOT NULL,
    created_at_us BIGINT  NOT NULL,
    updated_at_us BIGINT  NOT NULL
);
