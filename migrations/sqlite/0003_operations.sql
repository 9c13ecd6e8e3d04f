-- Operations: weekly command plans with their lifecycle, scheduled jobs with leases, the audit log,
-- and the drift flag of a formation.
CREATE TABLE command_plans (
    id               INTEGER PRIMARY KEY AUTOINCREMENT,
    formation_id     INTEGER NOT NULL REFERENCES formations(id),
    plan_id          INTEGER NOT NULL REFERENCES plans(id),
    state            TEXT    NOT NULL CHECK (state IN ('draft', 'approved', 'exported', 'superseded')),
    start_us         INTEGER NOT NULL,
    end_us           INTEGER NOT NULL,
    document         TEXT    NOT NULL,
    created_at_us    INTEGER NOT NULL,
    created_by       TEXT    NOT NULL,
    approved_by      TEXT,
    approved_at_us   INTEGER,
    exported_by      TEXT,
    exported_at_us   INTEGER,
    superseded_by    INTEGER REFERENCES command_plans(id),
    superseded_at_us INTEGER
);
CREATE INDEX command_plans_by_formation ON command_plans (formation_id, id);

-- One row per (formation, kind, slot): the unique key is what makes a scheduled run happen once.
CREATE TABLE jobs (
    id               INTEGER PRIMARY KEY AUTOINCREMENT,
    formation_id     INTEGER NOT NULL REFERENCES formations(id),
    kind             TEXT    NOT NULL CHECK (kind IN ('replan', 'command_plan')),
    slot_us          INTEGER NOT NULL,
    reason           TEXT    NOT NULL,
    state            TEXT    NOT NULL CHECK (state IN ('queued', 'running', 'succeeded', 'failed')),
    attempts         INTEGER NOT NULL,
    max_attempts     INTEGER NOT NULL,
    run_after_us     INTEGER NOT NULL,
    lease_owner      TEXT,
    lease_expires_us INTEGER,
    error            TEXT,
    plan_id          INTEGER REFERENCES plans(id),
    command_plan_id  INTEGER REFERENCES command_plans(id),
    created_at_us    INTEGER NOT NULL,
    started_at_us    INTEGER,
    finished_at_us   INTEGER,
    UNIQUE (formation_id, kind, slot_us)
);
CREATE INDEX jobs_runnable ON jobs (state, run_after_us);

CREATE TABLE audit_log (
    id           INTEGER PRIMARY KEY AUTOINCREMENT,
    at_us        INTEGER NOT NULL,
    actor        TEXT    NOT NULL,
    action       TEXT    NOT NULL,
    subject_kind TEXT    NOT NULL,
    subject_id   INTEGER NOT NULL,
    detail       TEXT    NOT NULL
);
CREATE INDEX audit_by_subject ON audit_log (subject_kind, subject_id, id);

ALTER TABLE formations ADD COLUMN drift TEXT;
