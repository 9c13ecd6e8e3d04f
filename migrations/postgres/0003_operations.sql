-- Operations: weekly command plans with their lifecycle, scheduled jobs with leases, the audit log,
-- and the drift flag of a formation.
CREATE TABLE command_plans (
    id               BIGSERIAL PRIMARY KEY,
    formation_id     BIGINT  NOT NULL REFERENCES formations(id),
    plan_id          BIGINT  NOT NULL REFERENCES plans(id),
    state            TEXT    NOT NULL CHECK (state IN ('draft', 'approved', 'exported', 'superseded')),
    start_us         BIGINT  NOT NULL,
    end_us           BIGINT  NOT NULL,
    document         TEXT    NOT NULL,
    created_at_us    BIGINT  NOT NULL,
    created_by       TEXT    NOT NULL,
    approved_by      TEXT,
    approved_at_us   BIGINT,
    exported_by      TEXT,
    exported_at_us   BIGINT,
    superseded_by    BIGINT  REFERENCES command_plans(id),
    superseded_at_us BIGINT
);
CREATE INDEX command_plans_by_formation ON command_plans (formation_id, id);

-- One row per (formation, kind, slot): the unique key is what makes a scheduled run happen once.
CREATE TABLE jobs (
    id               BIGSERIAL PRIMARY KEY,
    formation_id     BIGINT  NOT NULL REFERENCES formations(id),
    kind             TEXT    NOT NULL CHECK (kind IN ('replan', 'command_plan')),
    slot_us          BIGINT  NOT NULL,
    reason           TEXT    NOT NULL,
    state            TEXT    NOT NULL CHECK (state IN ('queued', 'running', 'succeeded', 'failed')),
    attempts         BIGINT  NOT NULL,
    max_attempts     BIGINT  NOT NULL,
    run_after_us     BIGINT  NOT NULL,
    lease_owner      TEXT,
    lease_expires_us BIGINT,
    error            TEXT,
    plan_id          BIGINT  REFERENCES plans(id),
    command_plan_id  BIGINT  REFERENCES command_plans(id),
    created_at_us    BIGINT  NOT NULL,
    started_at_us    BIGINT,
    finished_at_us   BIGINT,
    UNIQUE (formation_id, kind, slot_us)
);
CREATE INDEX jobs_runnable ON jobs (state, run_after_us);

CREATE TABLE audit_log (
    id           BIGSERIAL PRIMARY KEY,
    at_us        BIGINT  NOT NULL,
    actor        TEXT    NOT NULL,
    action       TEXT    NOT NULL,
    subject_kind TEXT    NOT NULL,
    subject_id   BIGINT  NOT NULL,
    detail       TEXT    NOT NULL
);
CREATE INDEX audit_by_subject ON audit_log (subject_kind, subject_id, id);

ALTER TABLE formations ADD COLUMN drift TEXT;
