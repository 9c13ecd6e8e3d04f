-- Stored plans (immutable once written): the input snapshot and the solver's result, as JSON.
CREATE TABLE plans (
    id            INTEGER PRIMARY KEY AUTOINCREMENT,
    formation_id  INTEGER NOT NULL REFERENCES formations(id),
    created_at_us INTEGER NOT NULL,
    epoch_us      INTEGER NOT NULL,
    status        TEXT    NOT NULL,
    input         TEXT    NOT NULL,
    result        TEXT    NOT NULL
);
CREATE INDEX plans_by_formation ON plans (formation_id, id);
