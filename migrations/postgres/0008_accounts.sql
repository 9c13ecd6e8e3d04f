-- Who may use the service. An account is a person (signs in with a password) or a service
-- (tooling, cron: bearer tokens only); its role decides what it may do. Names are unique
-- regardless of letter case (`name_key` is the lowercase name), never renamed or deleted:
-- the audit log names accounts, so a name always means the same account. Disabled accounts
-- keep their rows.
CREATE TABLE accounts (
    id             BIGSERIAL PRIMARY KEY,
    name           TEXT    NOT NULL,
    name_key       TEXT    NOT NULL UNIQUE,
    role           TEXT    NOT NULL CHECK (role IN ('viewer', 'operator', 'approver', 'admin')),
    password_hash  TEXT,
    created_at_us  BIGINT  NOT NULL,
    created_by     TEXT    NOT NULL,
    updated_at_us  BIGINT  NOT NULL,
    disabled_at_us BIGINT
);

-- Bearer tokens: only the SHA-256 of the secret is kept (the secret is 256 random bits, so a
-- fast hash is enough; it is shown once, at creation). `prefix` identifies it in lists.
CREATE TABLE api_tokens (
    id              BIGSERIAL PRIMARY KEY,
    account_id      BIGINT  NOT NULL REFERENCES accounts(id),
    name            TEXT    NOT NULL,
    secret_sha256   TEXT    NOT NULL UNIQUE,
    prefix          TEXT    NOT NULL,
    created_at_us   BIGINT  NOT NULL,
    created_by      TEXT    NOT NULL,
    expires_at_us   BIGINT,
    last_used_at_us BIGINT,
    revoked_at_us   BIGINT,
    revoked_by      TEXT
);
CREATE INDEX api_tokens_by_account ON api_tokens (account_id);

-- Dashboard sessions (the cookie's secret, hashed as tokens are).
CREATE TABLE sessions (
    secret_sha256 TEXT    PRIMARY KEY,
    account_id    BIGINT  NOT NULL REFERENCES accounts(id),
    created_at_us BIGINT  NOT NULL,
    expires_at_us BIGINT  NOT NULL
);
CREATE INDEX sessions_by_account ON sessions (account_id);
