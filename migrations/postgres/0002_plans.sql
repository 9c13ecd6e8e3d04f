-- Stored plans (immutable once written): the input snapshot and the solver's result, as JSON.
CREATE TABLE plans (
    id            BIGSERIAL PRIMARY KEY,
    formation_id  BIGINT  NOT NULL REFERENCES formations(id),
    created_at_us BIGINT  NOT NULL,
    epoch_us      BIGINT  NOT NULL,
    status        TEXT    NOT NULL,
    input         TEXT    NOT NULL,
    result        TEXT    NOT NULL
);
CREATE INDEX plans_by_formation ON plans (formation_id, id);
