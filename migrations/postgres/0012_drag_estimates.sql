-- Drag estimates (ops::drag): per satellite, the factor f = true decay / model decay of mean a
-- fitted to its tracking over a window ending at `epoch_us` (the last measurement), with its 1-σ.
-- Rows are kept (the history is the dashboard's chart); the audit log records each with its actor.
CREATE TABLE drag_estimates (
    id                BIGSERIAL PRIMARY KEY,
    satellite_id      BIGINT           NOT NULL REFERENCES satellites (id),
    epoch_us          BIGINT           NOT NULL,
    window_start_us   BIGINT           NOT NULL,
    factor            DOUBLE PRECISION NOT NULL,
    sigma             DOUBLE PRECISION NOT NULL,
    points_used       BIGINT           NOT NULL,
    span_s            DOUBLE PRECISION NOT NULL,
    residual_rms_m    DOUBLE PRECISION NOT NULL,
    chi2_reduced      DOUBLE PRECISION NOT NULL,
    predicted_decay_m DOUBLE PRECISION NOT NULL,
    created_at_us     BIGINT           NOT NULL,
    created_by        TEXT             NOT NULL
);
CREATE INDEX drag_estimates_by_satellite ON drag_estimates (satellite_id, epoch_us, id);
