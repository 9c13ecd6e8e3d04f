-- Operators' acknowledgements of alarms (ops::alarms). An alarm is not stored: it is a condition
-- of the stored state, computed at each read. An acknowledgement names one occurrence of it, its
-- key and the instant the condition started (`since_us`): when the condition clears and comes
-- back, the new occurrence starts at another instant and is unacknowledged. One per occurrence;
-- rows are kept (the audit log records the same acknowledgement with its actor).
CREATE TABLE alarm_acknowledgements (
    id                 INTEGER PRIMARY KEY AUTOINCREMENT,
    alarm_key          TEXT    NOT NULL,
    since_us           INTEGER NOT NULL,
    acknowledged_by    TEXT    NOT NULL,
    acknowledged_at_us INTEGER NOT NULL,
    comment            TEXT,
    UNIQUE (alarm_key, since_us)
);
