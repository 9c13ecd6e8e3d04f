-- Drag estimates (ops::drag): per satellite, the factor f = true decay / model decay of mean a
-- fitted to its tracking over a window ending at `epoch_us` (the last measurement), with its 1-σ.
-- Rows are kept (the history is the dashboard's chart); the audit log records each with its actor.
CREATE TABLE drag_estimates (
    id                INTEGER PRIMARY KEY AUTOINCREMENT,
    satellite_id      INTEGER NOT NULL REFERENCES satellites (id),
    epoch_us          INTEGER NOT NULL,
    window_start_us   INTEGER NOT NULL,
    factor            REAL    NOT NULL,
    sigma             REAL    NOT NULL,
    points_used       INTEGER NOT NULL,
    span_s            REAL    NOT NULL,
    residual_rms_m    REAL    NOT NULL,
    chi2_reduced      REAL    NOT NULL,
    predicted_decay_m REAL    NOT NULL,
    created_at_us     INTEGER NOT NULL,
    created_by        TEXT    NOT NULL
);
CREATE INDEX drag_estimates_by_satellite ON drag_estimates (satellite_id, epoch_us, id);
