-- The records in use (not quarantined) of a satellite by epoch, ties by id, with their mean a: the
-- latest record and a window of them (the fleet view, states, planning) are one probe each, and
-- the fleet view reads nothing else.
CREATE INDEX tracking_in_use ON tracking_records (satellite_id, epoch_us, id, mean_a_m)
    WHERE quarantined_at_us IS NULL;
