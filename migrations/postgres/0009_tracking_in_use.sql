-- The records in use (not quarantined) of a satellite by epoch, ties by id: the latest record and
-- a window of them (the fleet view, states, planning) are one index probe each.
CREATE INDEX tracking_in_use ON tracking_records (satellite_id, epoch_us, id)
    WHERE quarantined_at_us IS NULL;
