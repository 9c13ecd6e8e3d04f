-- A tracking record an operator quarantined: kept, but left out of states, drift and planning
-- until released. Who, why and when; all three NULL while the record is in use.
ALTER TABLE tracking_records ADD COLUMN quarantined_at_us BIGINT;
ALTER TABLE tracking_records ADD COLUMN quarantined_by TEXT;
ALTER TABLE tracking_records ADD COLUMN quarantine_reason TEXT;
