openapi: 3.1.0
info:
  title: dragfleet
  version: 0.1.0
  summary: Ground software for propulsion-free formation control by differential drag.
  description: |
    Satellites, tracking data (TLE/3LE, CCSDS OMM JSON, CCSDS OEM KVN, GPS state vectors),
    formations and their relative state. Every timestamp is ISO 8601 UTC with `Z`. Errors are
    RFC 9457 `application/problem+json` with a stable `type` and, for validation, the `field`.
    Every request but the probes and signing in is authenticated: a bearer token
    (`Authorization: Bearer dft_…`, from `dragfleet token create` or `POST /api/v1/tokens`), the
    dashboard's session cookie (`POST /api/v1/session`; cookie-signed writes must come from the
    dashboard's own origin), or, when configured, the identity header of a trusted reverse proxy.
    Each operation's `x-dragfleet-role` is the least role it needs (viewer < operator < approver <
    admin): 401 without a valid credential, 403 below that role. A command plan is approved and
    exported by an account other than its author. Every write is in the audit log under the
    account's name, with the fields before and after for satellites, formations and accounts. A
    Host header naming a host the service does not serve (`allowed_hosts`) is 421.

    Limits, each answered as a problem: a body over `max_body_bytes` is 413 on every route; a
    client (its account, else its address) past its rate limit (`rate_limit_per_s`,
    `rate_limit_burst`; 50/s with bursts of 200 by default) is 429 with Retry-After; a request not
    answered within `request_timeout_s` (120 s) is 503; a page size (`limit`) outside its range is
    400 naming `limit`. A connection that does not send its headers within
    `header_read_timeout_s` (10 s), or idles longer between requests, is closed. A formation
    has at most 20 members besides its chief and a horizon of at most 10,000 orbits.

    Every response carries `Dragfleet-Service-Time`: the service clock's now (ISO 8601 UTC with
    `Z`), against which ages such as `tracking_age_s` are measured; a drill or demo clock is not
    the client's.
  license:
    name: Apache-2.0
servers:
  - url: http://127.0.0.1:8080
security:
  - bearer: []
  - session: []
paths:
  /healthz:
    get:
      x-dragfleet-role: public
      security: []
      summary: Liveness.
      operationId: healthz
      responses:
        "200":
          description: The process is up.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Health" }
        default: { $ref: "#/components/responses/Problem" }
  /readyz:
    get:
      x-dragfleet-role: public
      security: []
      summary: Readiness (the database is reachable).
      operationId: readyz
      responses:
        "200":
          description: Ready.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Ready" }
        "503":
          description: The database is unreachable.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Ready" }
        default: { $ref: "#/components/responses/Problem" }
  /metrics:
    get:
      x-dragfleet-role: viewer
      summary: Prometheus text exposition (requests, latencies, ingested records, planner runs, and gauges of the stored state).
      description: >-
        Counters, and gauges read from the database at each scrape: per satellite the tracking age
        (dragfleet_satellite_tracking_age_seconds), per formation the drift flag and departure,
        jobs by kind and state with the overdue and unmade-good failures, the on-board command
        plan's end and the next uplink due (_timestamp_seconds, Unix time), and the newest plan's
        solve time. deploy/prometheus/dragfleet-alerts.yml holds the alert rules over them.
      operationId: metrics
      responses:
        "200":
          description: Metrics.
          content:
            text/plain:
              schema: { type: string }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/session:
    get:
      x-dragfleet-role: viewer
      summary: Who the request is signed in as.
      operationId: whoami
      responses:
        "200":
          description: The account and how it signed in.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/WhoAmI" }
        default: { $ref: "#/components/responses/Problem" }
    post:
      x-dragfleet-role: public
      security: []
      summary: Sign in with a name and password; sets the HttpOnly, SameSite=Strict session cookie.
      operationId: signIn
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              required: [name, password]
              properties:
                name: { type: string }
                password: { type: string }
      responses:
        "201":
          description: Signed in (Set-Cookie dragfleet_session).
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Session" }
        default: { $ref: "#/components/responses/Problem" }
    delete:
      x-dragfleet-role: viewer
      summary: Sign out (the session ends on the server and the cookie is cleared).
      operationId: signOut
      responses:
        "204": { description: Signed out. }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/session/password:
    post:
      x-dragfleet-role: viewer
      summary: Change one's own password (the account's sessions end).
      operationId: changePassword
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              required: [current_password, new_password]
              properties:
                current_password: { type: string }
                new_password: { type: string, minLength: 12, maxLength: 1024 }
      responses:
        "200":
          description: Changed.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Account" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/accounts:
    get:
      x-dragfleet-role: admin
      summary: List accounts.
      operationId: listAccounts
      responses:
        "200":
          description: Every account, by id.
          content:
            application/json:
              schema: { type: array, items: { $ref: "#/components/schemas/Account" } }
        default: { $ref: "#/components/responses/Problem" }
    post:
      x-dragfleet-role: admin
      summary: Create an account (a person with a password, or a service account for tokens).
      operationId: createAccount
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              required: [name, role]
              properties:
                name: { type: string, pattern: "^[A-Za-z0-9._@-]{1,64}$", description: "Unique whatever its letter case; the service's own names (scheduler, drift-watch, anonymous, cli) and their lookalikes are refused." }
                role: { $ref: "#/components/schemas/Role" }
                password: { type: [string, "null"], minLength: 12, maxLength: 1024, description: "None (or null): a service account, for tokens only." }
      responses:
        "201":
          description: Created.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Account" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/accounts/{id}:
    parameters:
      - { name: id, in: path, required: true, schema: { type: integer } }
    get:
      x-dragfleet-role: admin
      summary: One account.
      operationId: getAccount
      responses:
        "200":
          description: The account.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Account" }
        default: { $ref: "#/components/responses/Problem" }
    patch:
      x-dragfleet-role: admin
      summary: Change an account's role or password, or disable / enable it (the last enabled admin stays).
      operationId: updateAccount
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              properties:
                role: { oneOf: [{ $ref: "#/components/schemas/Role" }, { type: "null" }] }
                password: { type: [string, "null"], minLength: 12, maxLength: 1024 }
                disabled: { type: [boolean, "null"] }
      responses:
        "200":
          description: Changed.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Account" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/tokens:
    get:
      x-dragfleet-role: admin
      summary: List bearer tokens (never their secrets).
      operationId: listTokens
      responses:
        "200":
          description: Every token, by id.
          content:
            application/json:
              schema: { type: array, items: { $ref: "#/components/schemas/Token" } }
        default: { $ref: "#/components/responses/Problem" }
    post:
      x-dragfleet-role: admin
      summary: Issue a bearer token for an account (a service account is created with `role` when there is none); the secret is in this answer only.
      operationId: createToken
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              required: [account]
              properties:
                account: { type: string }
                role: { oneOf: [{ $ref: "#/components/schemas/Role" }, { type: "null" }] }
                name: { type: [string, "null"], description: "What the token is for (default: the account's name)." }
                expires_in_days: { type: [number, "null"], exclusiveMinimum: 0, maximum: 3650 }
      responses:
        "201":
          description: Issued.
          content:
            application/json:
              schema:
                type: object
                required: [token, secret]
                properties:
                  token: { $ref: "#/components/schemas/Token" }
                  secret: { type: string, description: "Send as `Authorization: Bearer <secret>`; shown only here." }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/tokens/{id}/revoke:
    parameters:
      - { name: id, in: path, required: true, schema: { type: integer } }
    post:
      x-dragfleet-role: admin
      summary: Revoke a token.
      operationId: revokeToken
      responses:
        "200":
          description: Revoked.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Token" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/satellites:
    get:
      x-dragfleet-role: viewer
      summary: List satellites.
      operationId: listSatellites
      responses:
        "200":
          description: All satellites, by id.
          content:
            application/json:
              schema: { type: array, items: { $ref: "#/components/schemas/Satellite" } }
        default: { $ref: "#/components/responses/Problem" }
    post:
      x-dragfleet-role: operator
      summary: Create a satellite.
      operationId: createSatellite
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/SatelliteInput" }
      responses:
        "201":
          description: Created.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Satellite" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/satellites/{id}:
    parameters:
      - { name: id, in: path, required: true, schema: { type: integer, minimum: 1 } }
    get:
      x-dragfleet-role: viewer
      summary: One satellite.
      operationId: getSatellite
      responses:
        "200":
          description: The satellite.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Satellite" }
        default: { $ref: "#/components/responses/Problem" }
    put:
      x-dragfleet-role: operator
      summary: Replace a satellite's fields.
      operationId: updateSatellite
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/SatelliteInput" }
      responses:
        "200":
          description: Updated.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Satellite" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/satellites/{id}/states:
    parameters:
      - { name: id, in: path, required: true, schema: { type: integer, minimum: 1 } }
      - { name: from, in: query, schema: { type: string, format: date-time } }
      - { name: to, in: query, schema: { type: string, format: date-time } }
    get:
      x-dragfleet-role: viewer
      summary: The satellite's mean-element history, by epoch.
      operationId: listStates
      responses:
        "200":
          description: States with from ≤ epoch ≤ to.
          content:
            application/json:
              schema: { type: array, items: { $ref: "#/components/schemas/State" } }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/satellites/{id}/drag-estimates:
    parameters:
      - { name: id, in: path, required: true, schema: { type: integer, minimum: 1 } }
    get:
      x-dragfleet-role: viewer
      summary: The satellite's drag-factor estimates, by epoch (the newest last).
      operationId: listDragEstimates
      parameters:
        - { name: limit, in: query, schema: { type: integer, minimum: 1, maximum: 1000, default: 200 }, description: The newest this many. }
      responses:
        "200":
          description: Estimates, oldest epoch first.
          content:
            application/json:
              schema: { type: array, items: { $ref: "#/components/schemas/DragEstimate" } }
        default: { $ref: "#/components/responses/Problem" }
    post:
      x-dragfleet-role: operator
      summary: Estimate the satellite's drag factor now from its tracking, store it and return it.
      description: |
        The factor f = true decay / model decay of mean a: a weighted least-squares fit of the
        mean a of the satellite's tracking records in use over the 3 days before its latest one
        (at least 5 epochs) against the decay the model predicts (the propagator's effective
        density at its latest record, following Vallado's profile with altitude) for the attitude
        on board: the exported command plans of its formations, the formation's
        `default_attitude` where none covered it (what the spacecraft holds there). σ is the
        formal 1-σ from σ_a = 10 m per mean a, inflated by √(χ²/ν) when the residuals are larger.
        Plans and command plans scale each satellite's decay by its latest estimate when its
        epoch is within 3 days of their start (`drag_factor` in their carried states and
        command documents), and start from its fitted mean a at that record (`fitted_a_m`) when
        the estimate fitted their latest tracking record (`fitted_a` in their carried states).
        Audited on the satellite (`satellite.drag_estimate`). 422 naming
        `tracking` (no tracking, too few epochs in the window) or `attitude` (the satellite flies
        in no formation, its formations disagree on the default attitude, or the model predicts
        no decay).
      operationId: createDragEstimate
      responses:
        "200":
          description: >-
            The same fit as the latest stored estimate (no new tracking, the same attitude on
            board): that estimate, nothing stored or audited.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/DragEstimate" }
        "201":
          description: The stored estimate.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/DragEstimate" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/tracking:
    post:
      x-dragfleet-role: operator
      summary: Ingest tracking data; one bad record never sinks the batch.
      description: |
        The format comes from `format` or the Content-Type: `text/plain` (TLE/3LE),
        `application/json` (OMM JSON when it has MEAN_MOTION, else GPS states),
        `application/x-ccsds-omm` (OMM KVN), `application/xml` (OMM XML, `<omm>` or `<ndm>`),
        `application/x-ccsds-oem` (OEM KVN). Frames accepted: TEME, GCRF, EME2000, ICRF, ITRF.
        Re-posting the same record creates nothing (`duplicate`). Records the physics forbids are
        rejected with the field named: perigee below 100 km, mean apogee above 1000 km (the drag
        model's range), unbound states (at or above escape speed, e ≥ 1), inclinations outside
        0–180°, epochs before Sputnik 1 (1957-10-04) or more than 1 day after the service clock,
        non-finite numbers, and control characters (NUL included) in names or records.
        A batch with at least one accepted or duplicate record is 200 with the report; an upload of
        which nothing could be read (not the format at all, no element set, every record rejected)
        is 422, a problem with the same report inside (`report`).
      operationId: ingestTracking
      parameters:
        - { name: format, in: query, schema: { type: string, enum: [tle, 3le, omm, omm-json, omm-kvn, omm-xml, oem, oem-kvn, gps, gps-json] } }
        - { name: source, in: query, schema: { type: string } }
      requestBody:
        required: true
        content:
          text/plain:
            schema: { type: string }
          application/json:
            schema:
              oneOf:
                - { $ref: "#/components/schemas/GpsState" }
                - { type: array }
                - { type: object }
          application/x-ccsds-oem:
            schema: { type: string }
          application/x-ccsds-omm:
            schema: { type: string }
          application/xml:
            schema: { type: string }
      responses:
        "200":
          description: The per-record report.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/IngestReport" }
        "422":
          description: Nothing in the upload could be read or stored; the per-record report is inside.
          content:
            application/problem+json:
              schema: { $ref: "#/components/schemas/IngestProblem" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/tracking/{id}/quarantine:
    parameters:
      - { name: id, in: path, required: true, schema: { type: integer, minimum: 1 } }
    post:
      x-dragfleet-role: operator
      summary: Hold a tracking record out of states, drift and planning (kept, audited, listed as quarantined) until released.
      operationId: quarantineTracking
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [reason]
              additionalProperties: false
              properties:
                reason: { type: string, minLength: 1, maxLength: 500, description: Why; printable text, no control characters. }
      responses:
        "200":
          description: The record, quarantined. 409 when it is quarantined already.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/State" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/tracking/{id}/release:
    parameters:
      - { name: id, in: path, required: true, schema: { type: integer, minimum: 1 } }
    post:
      x-dragfleet-role: operator
      summary: Put a quarantined tracking record back in use (audited).
      operationId: releaseTracking
      responses:
        "200":
          description: The record, in use again. 409 when it is not quarantined.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/State" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/formations:
    get:
      x-dragfleet-role: viewer
      summary: List formations.
      operationId: listFormations
      responses:
        "200":
          description: All formations.
          content:
            application/json:
              schema: { type: array, items: { $ref: "#/components/schemas/Formation" } }
        default: { $ref: "#/components/responses/Problem" }
    post:
      x-dragfleet-role: operator
      summary: Create a formation; targets are checked against the fundamental limit, the minimum maneuver time and the altitude floor.
      operationId: createFormation
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/FormationInput" }
      responses:
        "201":
          description: Created.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Formation" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/formations/{id}:
    parameters:
      - { name: id, in: path, required: true, schema: { type: integer, minimum: 1 } }
    get:
      x-dragfleet-role: viewer
      summary: One formation.
      operationId: getFormation
      responses:
        "200":
          description: The formation.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Formation" }
        default: { $ref: "#/components/responses/Problem" }
    put:
      x-dragfleet-role: operator
      summary: Replace a formation.
      operationId: updateFormation
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/FormationInput" }
      responses:
        "200":
          description: Updated.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Formation" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/formations/{id}/state:
    parameters:
      - { name: id, in: path, required: true, schema: { type: integer, minimum: 1 } }
    get:
      x-dragfleet-role: viewer
      summary: The relative state at the latest tracking epoch, members carried there with the attitude they flew (J2 secular rates, the propagator's decay).
      operationId: formationState
      responses:
        "200":
          description: Relative state.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/FormationState" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/formations/{id}/plans:
    parameters:
      - { name: id, in: path, required: true, schema: { type: integer, minimum: 1 } }
    get:
      x-dragfleet-role: viewer
      summary: The formation's plans, newest first, without their bodies (the full plan is GET /api/v1/plans/{id}).
      operationId: listPlans
      parameters:
        - { name: limit, in: query, description: "Page size; outside 1..500 is 400 naming limit.", schema: { type: integer, minimum: 1, maximum: 500, default: 20 } }
      responses:
        "200":
          description: Plan summaries.
          content:
            application/json:
              schema: { type: array, items: { $ref: "#/components/schemas/PlanSummary" } }
        default: { $ref: "#/components/responses/Problem" }
    post:
      x-dragfleet-role: operator
      summary: Plan the formation from a stated start (default now) and store the (immutable) plan.
      description: |
        Each satellite's latest tracked mean state is carried to the start with the attitude it
        actually flew (the exported command plans' commands; the formation's `default_attitude`
        where none covered it) and the propagator's decay (co-rotating atmosphere, geodetic
        altitude, J2..J6), then the canonical LP is solved about the chief's mean a there. The plan
        records both epochs and the carried states (`input.carried`). Tracking older than the
        service's limit (`max_tracking_age_h`, default 72 h) is refused with 422 naming the
        satellite and its age unless `accept_stale_tracking` is set. One solve at a time: a busy
        planner answers 503 with Retry-After.
      operationId: createPlan
      requestBody:
        required: false
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              properties:
                start:
                  type: string
                  default: now
                  description: '"now", "next_command_window" (the formation''s next weekly command plan) or an ISO 8601 UTC instant, now or later and within 14 days.'
                accept_stale_tracking: { type: boolean, default: false, description: Plan even from tracking older than the limit (recorded in the plan). }
                objective: { $ref: "#/components/schemas/PlanObjective", description: "What to minimize, instead of the formation's objective." }
      responses:
        "201":
          description: The stored plan.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Plan" }
        "503":
          description: The planner is busy; see Retry-After.
          headers:
            Retry-After: { schema: { type: integer } }
          content:
            application/problem+json:
              schema: { $ref: "#/components/schemas/Problem" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/formations/{id}/plan-preview:
    parameters:
      - { name: id, in: path, required: true, schema: { type: integer, minimum: 1 } }
    post:
      x-dragfleet-role: operator
      summary: The formation as the body edits it, planned from its tracking now; nothing is stored.
      description: |
        The body is the formation as `PUT /api/v1/formations/{id}` would store it, checked the
        same way. The plan is computed as `POST …/plans` would compute one starting now (the
        formation's flown commands carry its tracking), and only its outcome is answered: the
        maneuver time, the optimum, the solver's time and the age of the tracking it came from.
        Stale tracking is refused (422) as for plans; a busy planner answers 503 with Retry-After.
        The dashboard's formation editor asks for one as a target changes.
      operationId: previewFormationEdit
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/FormationInput" }
      responses:
        "200":
          description: The preview.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/PlanPreview" }
        "503":
          description: The planner is busy; see Retry-After.
          headers:
            Retry-After: { schema: { type: integer } }
          content:
            application/problem+json:
              schema: { $ref: "#/components/schemas/Problem" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/plan-preview:
    post:
      x-dragfleet-role: operator
      summary: A formation not created yet, planned from its satellites' tracking now; nothing is stored.
      description: As `POST /api/v1/formations/{id}/plan-preview`, for the body of `POST /api/v1/formations`.
      operationId: previewNewFormation
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/FormationInput" }
      responses:
        "200":
          description: The preview.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/PlanPreview" }
        "503":
          description: The planner is busy; see Retry-After.
          headers:
            Retry-After: { schema: { type: integer } }
          content:
            application/problem+json:
              schema: { $ref: "#/components/schemas/Problem" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/formations/{id}/slot-allocation:
    parameters:
      - { name: id, in: path, required: true, schema: { type: integer, minimum: 1 } }
    post:
      x-dragfleet-role: operator
      summary: Which member of the formation as the body edits it takes which of its targets (slots) so the maneuver ends soonest; nothing is stored.
      description: |
        The body is the formation as `PUT /api/v1/formations/{id}` would store it, checked the
        same way; its members' targets are the slots, the chief keeps its place. Each member's
        minimum time to each slot (alone against the chief, from its tracking now: bang, coast at
        the Δa bound, bang) gives the assignment that makes the latest of them least, and among
        those the least sum of squared times; the given order is kept when it is as good. Both
        orders are then planned as `POST …/plan-preview` plans, and the allocation is taken only if
        its plan settles no later (`taken`). To fly it, `PUT` the formation with each member's
        target replaced by its `members[].dtheta_f_deg` and `l`. Stale tracking is refused (422)
        as for plans; a busy planner answers 503 with Retry-After.
      operationId: allocateFormationSlots
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/FormationInput" }
      responses:
        "200":
          description: The allocation.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/SlotAllocation" }
        "503":
          description: The planner is busy; see Retry-After.
          headers:
            Retry-After: { schema: { type: integer } }
          content:
            application/problem+json:
              schema: { $ref: "#/components/schemas/Problem" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/slot-allocation:
    post:
      x-dragfleet-role: operator
      summary: A slot allocation of a formation not created yet; nothing is stored.
      description: As `POST /api/v1/formations/{id}/slot-allocation`, for the body of `POST /api/v1/formations`.
      operationId: allocateNewFormationSlots
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/FormationInput" }
      responses:
        "200":
          description: The allocation.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/SlotAllocation" }
        "503":
          description: The planner is busy; see Retry-After.
          headers:
            Retry-After: { schema: { type: integer } }
          content:
            application/problem+json:
              schema: { $ref: "#/components/schemas/Problem" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/plans/{id}:
    parameters:
      - { name: id, in: path, required: true, schema: { type: integer, minimum: 1 } }
    get:
      x-dragfleet-role: viewer
      summary: One plan.
      operationId: getPlan
      responses:
        "200":
          description: The plan.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Plan" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/formations/{id}/history:
    parameters:
      - { name: id, in: path, required: true, schema: { type: integer, minimum: 1 } }
    get:
      x-dragfleet-role: viewer
      summary: Measured relative states of each member at its tracking epochs (default the last 30 days).
      operationId: formationHistory
      parameters:
        - { name: from, in: query, schema: { type: string, format: date-time } }
        - { name: to, in: query, schema: { type: string, format: date-time } }
      responses:
        "200":
          description: History.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/History" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/formations/{id}/command-plans:
    parameters:
      - { name: id, in: path, required: true, schema: { type: integer, minimum: 1 } }
    get:
      x-dragfleet-role: viewer
      summary: Command plans of a formation, newest first.
      operationId: listCommandPlans
      parameters:
        - { name: limit, in: query, description: "Page size; outside 1..200 is 400 naming limit.", schema: { type: integer, minimum: 1, maximum: 200, default: 50 } }
      responses:
        "200":
          description: Command plans.
          content:
            application/json:
              schema: { type: array, items: { $ref: "#/components/schemas/CommandPlan" } }
        default: { $ref: "#/components/responses/Problem" }
    post:
      x-dragfleet-role: operator
      summary: "A draft command plan from the latest (or a named) plan: HIGH_DRAG / LOW_DRAG commands per satellite over [start, start + days)."
      description: |
        The window starts in the plan's first orbit and never in the past (422 naming `plan_id`
        when the plan's first orbit is over: plan again from now). Each pass's HIGH_DRAG duty is
        the plan's u on the satellite's physical scale, LOW_DRAG being u = area_low/area_high.
        Tracking older than the limit is refused as for plans unless `accept_stale_tracking`.
      operationId: createCommandPlan
      requestBody:
        required: false
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              properties:
                plan_id: { type: integer }
                start: { type: string, format: date-time, description: "Default: the next whole minute at or after now and the plan's start; must lie in the plan's first orbit." }
                days: { type: integer, minimum: 1, maximum: 14, description: "Default: the formation's command_plan_days." }
                accept_stale_tracking: { type: boolean, default: false }
      responses:
        "201":
          description: The draft.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/CommandPlan" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/command-plans/{id}:
    parameters:
      - { name: id, in: path, required: true, schema: { type: integer, minimum: 1 } }
    get:
      x-dragfleet-role: viewer
      summary: One command plan.
      operationId: getCommandPlan
      responses:
        "200":
          description: The command plan.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/CommandPlan" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/command-plans/{id}/approve:
    parameters:
      - { name: id, in: path, required: true, schema: { type: integer, minimum: 1 } }
    post:
      x-dragfleet-role: approver
      summary: "Approve a draft (403 for its creator; 409 unless a draft that fits the formation's latest plan). What is on board does not change; an earlier approved plan is replaced."
      operationId: approveCommandPlan
      parameters:
        - name: demo
          in: query
          description: "true marks the approval as the demo operator's (a simulated sky's, `dragfleet demo`); recorded in the audit entry, and refused (403) by a service not in demo mode."
          schema: { type: string, enum: ["true", "false"], default: "false" }
      responses:
        "200":
          description: The approved plan.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/CommandPlan" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/command-plans/{id}/export:
    parameters:
      - { name: id, in: path, required: true, schema: { type: integer, minimum: 1 } }
      - { name: format, in: query, schema: { type: string, enum: [json, csv, openmct], default: json } }
    post:
      x-dragfleet-role: approver
      summary: "Export (uplink) an approved plan: it is on board from now, the plan on board before it is replaced; records the export and returns the file (409 unless approved, or on board for a re-export; 409 when outdated)."
      operationId: exportCommandPlan
      responses:
        "200":
          description: "The file: JSON, CSV (satellite,norad_id,time_utc,command,orbit,duty) or an Open MCT plan (activities per satellite)."
          content:
            application/json:
              schema: { type: object }
            text/csv:
              schema: { type: string }
        default: { $ref: "#/components/responses/Problem" }
    get:
      x-dragfleet-role: viewer
      summary: The file of a plan already exported.
      operationId: downloadCommandPlan
      responses:
        "200":
          description: The file.
          content:
            application/json:
              schema: { type: object }
            text/csv:
              schema: { type: string }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/jobs:
    get:
      x-dragfleet-role: viewer
      summary: Scheduled and queued jobs, newest first.
      operationId: listJobs
      parameters:
        - { name: formation_id, in: query, schema: { type: integer } }
        - { name: limit, in: query, schema: { type: integer, minimum: 1, maximum: 500, default: 50 } }
      responses:
        "200":
          description: Jobs.
          content:
            application/json:
              schema: { type: array, items: { $ref: "#/components/schemas/Job" } }
        default: { $ref: "#/components/responses/Problem" }
    post:
      x-dragfleet-role: operator
      summary: Queue a re-plan or a command plan now (reason manual).
      operationId: queueJob
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [formation_id, kind]
              additionalProperties: false
              properties:
                formation_id: { type: integer }
                kind: { type: string, enum: [replan, command_plan] }
      responses:
        "202":
          description: Queued.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Job" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/audit:
    get:
      x-dragfleet-role: viewer
      summary: Who did what and when, newest first.
      operationId: listAudit
      parameters:
        - { name: subject_kind, in: query, schema: { type: string, enum: [command_plan, plan, formation, satellite, account] } }
        - { name: subject_id, in: query, schema: { type: integer } }
        - { name: limit, in: query, schema: { type: integer, minimum: 1, maximum: 1000, default: 100 } }
      responses:
        "200":
          description: Entries.
          content:
            application/json:
              schema: { type: array, items: { $ref: "#/components/schemas/AuditEntry" } }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/alarms:
    get:
      x-dragfleet-role: viewer
      summary: "The active alarms: the conditions of deploy/prometheus/dragfleet-alerts.yml judged from the stored state now (tracking stale or too old to plan, drift flag raised, jobs failed or overdue, the command plan on board running out or ended, the next uplink overdue), critical first, then the oldest first, each with its occurrence's acknowledgement."
      operationId: listAlarms
      responses:
        "200":
          description: The active alarms (none when all is well).
          content:
            application/json:
              schema: { $ref: "#/components/schemas/AlarmList" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/alarms/{key}/acknowledge:
    parameters:
      - { name: key, in: path, required: true, schema: { type: string, minLength: 1 }, description: "The alarm's key, e.g. tracking_stale:satellite:12." }
    post:
      x-dragfleet-role: operator
      summary: "Acknowledge the current occurrence of an active alarm (stored with an audit entry on its satellite or formation). An acknowledgement holds for that occurrence only: when the condition clears and comes back, the alarm is unacknowledged again."
      operationId: acknowledgeAlarm
      requestBody:
        required: false
        description: Optional; an empty body acknowledges without a comment.
        content:
          application/json:
            schema: { $ref: "#/components/schemas/AlarmAcknowledgeInput" }
      responses:
        "200":
          description: The alarm, acknowledged. 404 when no alarm of that key is active, 409 when this occurrence is acknowledged already.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Alarm" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/fleet:
    get:
      x-dragfleet-role: viewer
      summary: Every satellite with its latest tracking, mean altitude, decay rate and attitude on board (from the command plan on board).
      operationId: fleet
      responses:
        "200":
          description: The fleet.
          content:
            application/json:
              schema: { type: array, items: { $ref: "#/components/schemas/FleetEntry" } }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/fleet/commands:
    get:
      x-dragfleet-role: viewer
      summary: "The week view: every satellite's commanded attitude over [from, to] (default now to 14 days on): the plan on board and the approved one waiting for uplink, the attitude now and the next switch."
      operationId: fleetCommands
      parameters:
        - { name: from, in: query, schema: { type: string, format: date-time } }
        - { name: to, in: query, schema: { type: string, format: date-time }, description: "At most 31 days after from." }
      responses:
        "200":
          description: The fleet's commands.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/FleetWeek" }
        default: { $ref: "#/components/responses/Problem" }
  /api/v1/feasibility:
    get:
      x-dragfleet-role: viewer
      summary: Linear coefficients k1..k4 and ΔΩ per revolution of Δθ at an orbit.
      operationId: feasibility
      parameters:
        - { name: altitude_km, in: query, required: true, schema: { type: number, exclusiveMinimum: 0, maximum: 1000 } }
        - { name: inclination_deg, in: query, required: true, schema: { type: number, minimum: 0, maximum: 180 } }
        - { name: mass_kg, in: query, schema: { type: number } }
        - { name: drag_coefficient, in: query, schema: { type: number } }
        - { name: area_high_m2, in: query, schema: { type: number } }
        - { name: u_min, in: query, schema: { type: number } }
        - { name: u_max, in: query, schema: { type: number } }
        - { name: dtheta_f_deg, in: query, schema: { type: number }, description: "A target's Δθ_f: with it (or l) the answer has `target`." }
        - { name: l, in: query, schema: { type: integer, minimum: -1000, maximum: 1000 } }
        - { name: da_min_km, in: query, schema: { type: number, maximum: 0, default: -10 } }
        - { name: da_max_km, in: query, schema: { type: number, minimum: 0, default: 10 } }
      responses:
        "200":
          description: Coefficients.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Feasibility" }
        default: { $ref: "#/components/responses/Problem" }
components:
  securitySchemes:
    bearer:
      type: http
      scheme: bearer
      description: "An API token (`dft_…`), from `dragfleet token create --name NAME --role ROLE` or `POST /api/v1/tokens`; it acts as its account."
    session:
      type: apiKey
      in: cookie
      name: dragfleet_session
      description: "The dashboard's session (`POST /api/v1/session`): HttpOnly, SameSite=Strict, Secure behind TLS. Writes signed with it must carry the dashboard's own Origin."
  responses:
    Problem:
      description: An RFC 9457 problem.
      content:
        application/problem+json:
          schema: { $ref: "#/components/schemas/Problem" }
  schemas:
    Role:
      type: string
      enum: [viewer, operator, approver, admin]
      description: "viewer reads; operator also writes, plans and drafts command plans; approver also approves and exports them; admin also manages accounts and tokens."
    Account:
      type: object
      required: [id, name, role, has_password, created_at, created_by, updated_at, disabled_at]
      properties:
        id: { type: integer }
        name: { type: string }
        role: { $ref: "#/components/schemas/Role" }
        has_password: { type: boolean, description: "Signs in with a password (a person); false: tokens only (a service)." }
        created_at: { $ref: "#/components/schemas/Instant" }
        created_by: { type: string }
        updated_at: { $ref: "#/components/schemas/Instant" }
        disabled_at: { oneOf: [{ $ref: "#/components/schemas/Instant" }, { type: "null" }] }
    Token:
      type: object
      required: [id, account_id, account, role, name, prefix, created_at, created_by, expires_at, last_used_at, revoked_at, revoked_by]
      properties:
        id: { type: integer }
        account_id: { type: integer }
        account: { type: string }
        role: { $ref: "#/components/schemas/Role" }
        name: { type: string }
        prefix: { type: string, description: The secret's first characters, to recognise it. }
        created_at: { $ref: "#/components/schemas/Instant" }
        created_by: { type: string }
        expires_at: { oneOf: [{ $ref: "#/components/schemas/Instant" }, { type: "null" }] }
        last_used_at: { oneOf: [{ $ref: "#/components/schemas/Instant" }, { type: "null" }], description: To the minute. }
        revoked_at: { oneOf: [{ $ref: "#/components/schemas/Instant" }, { type: "null" }] }
        revoked_by: { type: [string, "null"] }
    Session:
      type: object
      required: [account, expires_at]
      properties:
        account: { $ref: "#/components/schemas/Account" }
        expires_at: { $ref: "#/components/schemas/Instant" }
    WhoAmI:
      type: object
      required: [id, name, role, via]
      properties:
        id: { type: integer }
        name: { type: string }
        role: { $ref: "#/components/schemas/Role" }
        via: { type: string, enum: [token, session, proxy] }
    Problem:
      type: object
      required: [type, title, status, detail]
      properties:
        type: { type: string, description: "urn:dragfleet:problem:<kind> (validation, bad-request, unauthenticated (401), forbidden (403: below the route's role, the two-person rule), cross-origin (403), misdirected-host (421), not-found, conflict, unsupported-media-type, infeasible, no-records, busy, payload-too-large, rate-limited (429, with Retry-After), timeout (503), internal)" }
        title: { type: string }
        status: { type: integer }
        detail: { type: string }
        field: { type: string, description: The offending field, for validation and infeasible targets. }
    Health:
      type: object
      required: [status]
      properties:
        status: { const: ok }
    Ready:
      type: object
      required: [status, database]
      properties:
        status: { enum: [ready, unavailable] }
        database: { enum: [sqlite, postgres] }
    SatelliteInput:
      type: object
      required: [name, mass_kg, drag_coefficient, area_high_m2, area_low_m2]
      additionalProperties: false
      properties:
        name: { type: string, minLength: 1, maxLength: 64 }
        norad_id:
          description: Catalog number as an integer, digits, or TLE Alpha-5 (A0000 = 100000).
          oneOf: [{ type: integer }, { type: string }, { type: "null" }]
        cospar_id: { type: [string, "null"], examples: ["1998-067A"] }
        mass_kg: { type: number, minimum: 0.1, maximum: 1000000 }
        drag_coefficient: { type: number, minimum: 1, maximum: 4 }
        area_high_m2: { type: number, exclusiveMinimum: 0, description: "area_high_m2 / mass_kg must lie in 0.0001–0.3 m²/kg (a units slip is refused)." }
        area_low_m2: { type: number, exclusiveMinimum: 0, description: "Smaller than area_high_m2: LOW_DRAG flies u = area_low/area_high, the lowest u_min of any formation it is in." }
    Satellite:
      type: object
      required: [id, name, norad_id, cospar_id, mass_kg, drag_coefficient, area_high_m2, area_low_m2, created_at, updated_at]
      properties:
        id: { type: integer }
        name: { type: string }
        norad_id: { type: [integer, "null"] }
        cospar_id: { type: [string, "null"] }
        mass_kg: { type: number }
        drag_coefficient: { type: number }
        area_high_m2: { type: number }
        area_low_m2: { type: number }
        created_at: { $ref: "#/components/schemas/Instant" }
        updated_at: { $ref: "#/components/schemas/Instant" }
    Instant:
      type: string
      format: date-time
      pattern: "Z$"
    MeanElements:
      type: object
      required: [a_m, altitude_km, e, inclination_deg, raan_deg, arg_latitude_deg]
      properties:
        a_m: { type: number, description: Mean semi-major axis (one-orbit average; angles in TEME of the epoch). }
        altitude_km: { type: number }
        e: { type: number }
        inclination_deg: { type: number }
        raan_deg: { type: number }
        arg_latitude_deg: { type: number }
    State:
      type: object
      required: [record_id, epoch, format, frame, source, received_at, mean_elements, quarantine]
      properties:
        record_id: { type: integer }
        epoch: { $ref: "#/components/schemas/Instant" }
        format: { enum: [tle, omm, oem, gps] }
        frame: { type: string }
        source: { type: [string, "null"] }
        received_at: { $ref: "#/components/schemas/Instant" }
        mean_elements: { $ref: "#/components/schemas/MeanElements" }
        quarantine:
          description: Set while an operator holds the record out of states, drift and planning; null when in use.
          oneOf:
            - { type: "null" }
            - type: object
              required: [by, reason, at]
              properties:
                by: { type: string }
                reason: { type: string }
                at: { $ref: "#/components/schemas/Instant" }
    DragEstimate:
      type: object
      required: [id, satellite_id, epoch, window_start, factor, sigma, points_used, span_s, residual_rms_m, chi2_reduced, predicted_decay_m, created_at, created_by]
      properties:
        id: { type: integer }
        satellite_id: { type: integer }
        epoch: { $ref: "#/components/schemas/Instant", description: "The last measurement of the fit: the estimate holds up to then." }
        window_start: { $ref: "#/components/schemas/Instant", description: The first measurement of the fit. }
        factor: { type: number, description: "f = true decay / model decay of mean a." }
        sigma: { type: number, description: "1-σ of f (formal, inflated by √(χ²/ν) when above 1)." }
        points_used: { type: integer }
        span_s: { type: number }
        residual_rms_m: { type: number }
        chi2_reduced: { type: number, description: "χ²/ν of the residuals with σ_a = 10 m." }
        predicted_decay_m: { type: number, description: "The model's decay over the span at f = 1 (negative)." }
        fitted_a_m: { type: [number, "null"], description: "The fitted mean a at epoch: the fit's curve through the window, which plans start from instead of the last record alone (null in estimates stored before it was kept)." }
        fitted_a_sigma_m: { type: [number, "null"], description: Its 1-σ (inflated as sigma). }
        fitted_record_id: { type: [integer, "null"], description: "The tracking record of the fit's last measurement, where fitted_a_m is." }
        created_at: { $ref: "#/components/schemas/Instant" }
        created_by: { type: string }
    DragFactorUsed:
      type: object
      description: The drag factor a carry was scaled by (the satellite's latest estimate, recent at the start).
      required: [estimate_id, factor, sigma, epoch, age_s]
      properties:
        estimate_id: { type: integer }
        factor: { type: number, description: "The factor the decay was scaled by: the estimate's, pooled with the formation's other recent estimates (random effects, DerSimonian–Laird: factors that differ by no more than their noise all take their weighted mean)." }
        estimated_factor: { type: number, description: "The estimate's own factor (absent in plans made before pooling: then factor)." }
        sigma: { type: number, description: "The estimate's 1σ." }
        epoch: { $ref: "#/components/schemas/Instant" }
        age_s: { type: number, description: "The estimate's age at the plan's start." }
    GpsState:
      type: object
      required: [epoch, position_m, velocity_m_s]
      properties:
        norad_id: { oneOf: [{ type: integer }, { type: string }] }
        name: { type: string }
        epoch: { type: string, format: date-time }
        frame: { enum: [GCRF, EME2000, ICRF, J2000, TEME, ITRF] }
        position_m: { type: array, items: { type: number }, minItems: 3, maxItems: 3 }
        velocity_m_s: { type: array, items: { type: number }, minItems: 3, maxItems: 3 }
    RecordError:
      type: object
      required: [line, message]
      properties:
        line: { type: integer }
        column: { type: integer }
        field: { type: string }
        message: { type: string }
    RecordReport:
      type: object
      required: [index, line, status]
      properties:
        index: { type: integer }
        line: { type: integer }
        status: { enum: [accepted, duplicate, rejected] }
        satellite_id: { type: integer }
        record_id: { type: integer }
        epoch: { $ref: "#/components/schemas/Instant" }
        error: { $ref: "#/components/schemas/RecordError" }
    IngestReport:
      type: object
      required: [format, accepted, duplicate, rejected, records]
      properties:
        format: { enum: [tle, omm, omm-kvn, omm-xml, oem, gps] }
        accepted: { type: integer }
        duplicate: { type: integer }
        rejected: { type: integer }
        records: { type: array, items: { $ref: "#/components/schemas/RecordReport" } }
    IngestProblem:
      allOf:
        - { $ref: "#/components/schemas/Problem" }
        - type: object
          required: [report]
          properties:
            report: { $ref: "#/components/schemas/IngestReport" }
    MemberInput:
      type: object
      required: [satellite_id]
      additionalProperties: false
      properties:
        satellite_id: { type: integer }
        dtheta_f_deg: { type: number }
        dtheta_f_rev: { type: number }
        l: { type: integer, description: Whole relative revolutions. }
        draan_f_deg: { type: number, description: "Wanted ΔΩ_f instead of l: must lie on ΔΩ_f = k4 (Δθ_f + 2πℓ)." }
    FormationInput:
      type: object
      required: [name, chief_id, members, da_min_km, da_max_km, horizon_orbits]
      additionalProperties: false
      properties:
        name: { type: string, minLength: 1, maxLength: 64 }
        chief_id: { type: integer }
        members: { type: array, minItems: 1, maxItems: 20, items: { $ref: "#/components/schemas/MemberInput" } }
        da_min_km: { type: number, maximum: 0 }
        da_max_km: { type: number, minimum: 0 }
        u_min: { type: number, default: 0.2, description: "At least every satellite's area_low/area_high (what LOW_DRAG flies)." }
        u_max: { type: number, default: 1.0, maximum: 1, description: "At most 1 (HIGH_DRAG)." }
        horizon_orbits: { type: integer, minimum: 2, maximum: 10000 }
        w_theta: { type: number, default: 1.0 }
        objective: { $ref: "#/components/schemas/PlanObjective" }
        min_separation_km: { type: number, minimum: 0, maximum: 1000, default: 1, description: "Closest approach wanted between any two of its satellites once apart: plans flag the pairs that come closer (result.separations[].below_minimum)." }
        keep_apart: { type: boolean, default: true, description: "Hold pairs at least min_separation_km apart: the planner holds them short of places along the track they have no need to pass (result.kept_apart, result.separation_bounds), each re-plan starting from the last plan's bounds, and refuses (422) a plan whose targets need a closer pass, naming the pair and the orbit. false: the paper's LP, closer pairs flagged only." }
        replan_every_hours: { type: number, default: 24 }
        replan_at_utc: { type: string, default: "02:00", pattern: "^[0-2][0-9]:[0-5][0-9]$" }
        altitude_floor_km: { type: number, default: 250 }
        placement: { type: string, enum: [eclipse_only, argument_of_latitude], default: argument_of_latitude, description: "Where HIGH_DRAG windows go: only in eclipse (centred on it), or centred on an argument of latitude." }
        placement_center_deg: { type: number, minimum: 0, exclusiveMaximum: 360, default: 180, description: "180: the descending node." }
        min_dwell_s: { type: number, minimum: 0, maximum: 3600, default: 120 }
        eclipse_margin_s: { type: number, minimum: 0, maximum: 600, default: 30 }
        command_plan_weekday: { type: string, default: monday }
        command_plan_at_utc: { type: string, default: "00:00", pattern: "^[0-2][0-9]:[0-5][0-9]$" }
        command_plan_days: { type: integer, minimum: 1, maximum: 14, default: 7 }
        drift_dtheta_deg: { type: number, exclusiveMinimum: 0, default: 0.5 }
        drift_da_m: { type: number, exclusiveMinimum: 0, default: 200 }
        default_attitude: { type: string, enum: [HIGH_DRAG, LOW_DRAG], default: LOW_DRAG, description: "What the satellites hold where no exported command plan covers them; plans carry tracking forward with it there." }
    Formation:
      type: object
      required: [id, name, chief_id, members, da_min_km, da_max_km, u_min, u_max, horizon_orbits, w_theta, objective, min_separation_km, keep_apart, replan_every_hours, replan_at_utc, altitude_floor_km, placement, placement_center_deg, min_dwell_s, eclipse_margin_s, command_plan_weekday, command_plan_at_utc, command_plan_days, drift_dtheta_deg, drift_da_m, default_attitude, drift, schedule, created_at, updated_at]
      properties:
        id: { type: integer }
        name: { type: string }
        chief_id: { type: integer }
        members:
          type: array
          items:
            type: object
            required: [satellite_id, dtheta_f_deg, l, target_dtheta_deg]
            properties:
              satellite_id: { type: integer }
              dtheta_f_deg: { type: number }
              l: { type: integer }
              target_dtheta_deg: { type: number, description: Unwrapped Δθ* = Δθ_f + 360° ℓ. }
              target_draan_deg: { type: number, description: "k4 Δθ* at the chief's latest mean orbit." }
        da_min_km: { type: number }
        da_max_km: { type: number }
        u_min: { type: number }
        u_max: { type: number }
        horizon_orbits: { type: integer }
        w_theta: { type: number }
        objective: { $ref: "#/components/schemas/PlanObjective" }
        min_separation_km: { type: number }
        keep_apart: { type: boolean }
        replan_every_hours: { type: number }
        replan_at_utc: { type: string }
        altitude_floor_km: { type: number }
        placement: { type: string, enum: [eclipse_only, argument_of_latitude] }
        placement_center_deg: { type: number }
        min_dwell_s: { type: number }
        eclipse_margin_s: { type: number }
        command_plan_weekday: { type: string }
        command_plan_at_utc: { type: string }
        command_plan_days: { type: integer }
        drift_dtheta_deg: { type: number }
        drift_da_m: { type: number }
        default_attitude: { type: string, enum: [HIGH_DRAG, LOW_DRAG] }
        drift:
          description: "Set by the drift watch when tracking departed by more than a threshold from the plan the satellites fly (the command plan in force's, else the latest plan); cleared by the next plan, or, when raised against commands on board (command_plan_id), by the next command plan's export."
          oneOf:
            - type: "null"
            - type: object
              required: [detected_at, satellite_id, dtheta_departure_deg, da_departure_m, plan_id]
              properties:
                detected_at: { $ref: "#/components/schemas/Instant" }
                satellite_id: { type: integer }
                tracking_epoch: { $ref: "#/components/schemas/Instant" }
                dtheta_departure_deg: { type: number }
                da_departure_m: { type: number }
                plan_id: { type: integer }
                command_plan_id: { type: integer, description: "The command plan in force whose commands departed; absent when none was." }
                replan_job_id: { type: [integer, "null"] }
                conjunction:
                  type: object
                  description: "A pair the commands on board bring closer than min_separation_km before they end, flown from where tracking has the pair now, though the plan they fly kept it apart; raises the flag whatever the departures' size. Absent: none."
                  required: [satellite_id, other_satellite_id, predicted_km, at, da_m, min_separation_km, planned_km]
                  properties:
                    satellite_id: { type: integer }
                    other_satellite_id: { type: integer }
                    predicted_km: { type: number, description: The predicted closest approach. }
                    at: { $ref: "#/components/schemas/Instant" }
                    da_m: { type: number, description: "Their Δa there (other − one)." }
                    min_separation_km: { type: number }
                    planned_km: { type: number, description: The closest the plan flown predicted for the pair over the same span. }
        schedule:
          type: object
          required: [next_replan, next_command_plan]
          properties:
            next_replan: { $ref: "#/components/schemas/Instant" }
            next_command_plan: { $ref: "#/components/schemas/Instant" }
        k4: { type: number }
        created_at: { $ref: "#/components/schemas/Instant" }
        updated_at: { $ref: "#/components/schemas/Instant" }
    FormationState:
      type: object
      required: [formation_id, epoch, oldest_tracking_age_s, chief_altitude_km, members]
      properties:
        formation_id: { type: integer }
        epoch: { $ref: "#/components/schemas/Instant" }
        oldest_tracking_age_s: { type: number }
        chief_altitude_km: { type: number }
        members:
          type: array
          items:
            type: object
            required: [satellite_id, tracking_epoch, dtheta_deg, dtheta_wrapped_deg, draan_deg, da_m, spherical_distance_km, target_dtheta_deg]
            properties:
              satellite_id: { type: integer }
              tracking_epoch: { $ref: "#/components/schemas/Instant" }
              dtheta_deg: { type: number, description: "Unwrapped (revolution count from ΔΩ / k4)." }
              dtheta_wrapped_deg: { type: number }
              draan_deg: { type: number }
              da_m: { type: number }
              spherical_distance_km: { type: number }
              target_dtheta_deg: { type: number }
    PlanObjective:
      type: string
      enum: [l1, min_time]
      default: l1
      description: |
        What plans minimize. `l1`: the paper's cost, w_θ Σ |Δθ − Δθ*| + Σ u (members share the
        chief's drag, so its optimum may settle well after the fastest arrival). `min_time`: the
        earliest node at which every member can hold its target (a bisection on the arrival node,
        one LP per test), then the least drag Σ u that arrives there; the paper's plan of the same
        problem is reported beside it (`minimum_time`). Several LPs: slower than `l1`.
    Separation:
      type: object
      additionalProperties: false
      required: [satellite_id, other_satellite_id, min_separation_km, at_orbits, at, da_m, crossing, below_minimum, eccentricity_m]
      description: |
        A pair's closest predicted approach over a plan, counted once the pair has been farther
        apart than the formation's min_separation_km (a common deployment starts them together):
        √(max(|Δa| − ε, 0)² + max(c − 2ε, 0)²), c the chord of the along-track angle
        Δθ + ΔΩ cos i and ε = a|Δe| the difference of their mean eccentricity vectors (about the
        mean separations the pair moves ±ε radially and ±2ε along the track over an orbit), with
        the cross-track term (a (Δi sin u − ΔΩ sin i cos u)) at its zero, which it reaches twice
        an orbit, where the planes cross: a bound below the true separation whatever the argument of latitude u,
        and what the planner keeps. Beside it, expected_km counts the phase.
        Evaluated along the exact zero-order hold of every step, at its ends and at each crossing.
      properties:
        satellite_id: { type: integer }
        other_satellite_id: { type: integer }
        min_separation_km: { type: number }
        at_orbits: { type: number, description: Orbits from the plan's start. }
        at: { $ref: "#/components/schemas/Instant" }
        da_m: { type: number, description: "Δa between them then (other − satellite)." }
        crossing: { type: boolean, description: "At the same place along the track: Δa alone separates them." }
        below_minimum: { type: boolean, description: "Closer than the formation's min_separation_km (never, in a plan made with keep_apart)." }
        eccentricity_m: { type: number, minimum: 0, description: "ε = a|Δe| between them at the plan's start [m], from their tracked mean eccentricity vectors: a crossing kept apart is passed at |Δa| ≥ min_separation_km + ε (0 in plans made before it was counted)." }
        expected_km: { type: number, minimum: 0, description: "The separation then with the orbit's phase counted [km], a prediction beside the bound: the least over the argument of latitude u of the first-order relative motion (radially Δa − a Δe·(cos u, sin u), along the track a ψ + 2a Δe·(sin u, −cos u), across it a (Δi sin u − ΔΩ sin i cos u), Δi the mean inclinations' difference; at a crossing without the along-track part, which sweeps through zero as they pass), Δe the difference of the two satellites' own mean eccentricity vectors turned by J2 to then, the one ahead in node turned by ΔΩ cos i more (it is that far behind in argument of latitude when abreast). Where a perigee is unknown, or the bound is over three times the minimum, the bound. The planner keeps min_separation_km, not this. Absent in plans made before it was reported." }
    SeparationBound:
      type: object
      additionalProperties: false
      required: [satellite_id, other_satellite_id, dtheta_min_deg, dtheta_max_deg, carried_from_plan_id]
      description: |
        A bound the planner held a pair's relative Δθ(other) − Δθ(satellite) within (unwrapped,
        so the same place along the track from plan to plan): the pair stays short of a place it
        has no need to pass (keep_apart). Each re-plan of the formation starts from its last
        plan's bounds when the satellites and targets are the same, so a pair held back stays
        held back; a bound the pair is already past, or that no plan from the new start keeps,
        is dropped and listed with why.
      properties:
        satellite_id: { type: integer }
        other_satellite_id: { type: integer }
        dtheta_min_deg: { type: [number, "null"], description: "Least Δθ(other) − Δθ(satellite) [deg]; null for none." }
        dtheta_max_deg: { type: [number, "null"], description: "Greatest [deg]; null for none." }
        holds_from: { $ref: "#/components/schemas/Instant", description: "When it starts to hold (a pair deployed together is held out of the other's place once the plan has taken it out); absent: from the plan's start." }
        carried_from_plan_id: { type: [integer, "null"], description: "The plan it was carried from; null for a bound this plan added." }
        dropped_because: { type: string, description: "In separation_bounds_dropped: why this plan did not keep it." }
    HorizonCut:
      type: object
      additionalProperties: false
      description: "The formation's horizon cut short: a satellite leaves the atmosphere model's range (150 km) before it ends, where the mean-element prediction ends; the plan stops 10 orbits before the first to leave it, holding LOW_DRAG (u_min, the least drag any plan gives it; checked every 10 orbits) or, where the plan's own drag takes one there sooner, flying that plan (up to three times)."
      required: [formation_horizon_orbits, horizon_orbits, satellite_id, floor_km, floor_reached_at]
      properties:
        formation_horizon_orbits: { type: integer, description: "The formation's horizon_orbits." }
        horizon_orbits: { type: integer, description: "The horizon planned." }
        satellite_id: { type: integer, description: "The satellite that reaches 150 km first, holding u_min or flying the plan cut last." }
        floor_km: { type: number, description: "150." }
        floor_reached_at: { $ref: "#/components/schemas/Instant" }
    FloorUntil:
      type: object
      additionalProperties: false
      description: "The altitude floor held to the maneuver's end. A satellite holding LOW_DRAG (u_min) reaches altitude_floor_km within the plan whatever it commands (mean a only falls), so the floor is held to where the maneuver ends: every satellite's drag to there within what takes it to the floor. After it, in formation, the satellites reach the floor holding u_min. So too where no plan holds the floor to the plan's end though u_min alone would within it (levelling the formation at the end over a long descent asks more drag of the highest satellite than its budget; the LP's k3 is the start's): floor_reached_at is then after the plan's end; so it may be too in a plan cut again where its own drag would take a satellite below 150 km (horizon_cut), where u_min reaches the floor within the horizon first cut."
      required: [until_orbits, until, satellite_id, floor_reached_at, altitude_km]
      properties:
        until_orbits: { type: integer, description: "Orbits from the plan's start the floor is held over: the maneuver's end, or where the first satellite reaches the floor holding u_min if the maneuver does not end before." }
        until: { $ref: "#/components/schemas/Instant" }
        satellite_id: { type: integer, description: "The satellite that reaches the floor first holding u_min." }
        floor_reached_at: { $ref: "#/components/schemas/Instant" }
        altitude_km: { type: array, items: { type: number }, description: "Each satellite's mean altitude at until, in satellite_ids order." }
    MinimumTime:
      type: object
      additionalProperties: false
      required: [arrival_orbits, arrival, arrival_tests, l1_maneuver_orbits, l1_paper_cost, l1_drag_orbits, search_time_ms]
      properties:
        arrival_orbits: { type: number, description: Orbits from the start to the earliest node at which every member can hold its target (the discrete minimum time). }
        arrival: { $ref: "#/components/schemas/Instant" }
        arrival_tests: { type: integer, description: Arrival LPs the bisection solved. }
        l1_maneuver_orbits: { type: [integer, "null"], description: "When the paper's (l1) plan of the same problem settles; null: not within the horizon." }
        l1_paper_cost: { type: number, description: "The l1 optimum." }
        l1_drag_orbits: { type: number, description: "The l1 plan's drag Σ h u [orbits]." }
        search_time_ms: { type: number, description: Wall time of the search, both plans included. }
    PlanPreview:
      type: object
      additionalProperties: false
      required: [computed_at, oldest_tracking_epoch, tracking_age_s, status, objective_kind, objective, paper_cost, minimum_time, kept_apart, iterations, solve_time_ms, horizon_orbits, period_s, maneuver_orbits, maneuver_days, predicted_completion, altitude_floor_km, lowest_altitude_km, floor_limited, lifetime_months, reentry_at, lifetime_after_maneuver_months, horizon_cut, floor_until]
      properties:
        computed_at: { $ref: "#/components/schemas/Instant" }
        oldest_tracking_epoch: { $ref: "#/components/schemas/Instant" }
        tracking_age_s: { type: number, description: Age of the oldest tracking it came from. }
        status: { type: string, description: The solver's status. }
        objective_kind: { $ref: "#/components/schemas/PlanObjective" }
        objective: { type: number, description: "The LP's optimum: the paper's cost (l1) or the drag (min_time)." }
        paper_cost: { type: [number, "null"], description: "The paper's cost of the plan." }
        minimum_time: { oneOf: [{ $ref: "#/components/schemas/MinimumTime" }, { type: "null" }] }
        kept_apart: { type: array, items: { type: array, items: { type: integer }, minItems: 2, maxItems: 2 }, description: "Pairs (satellite ids) held short of a place along the track they had no need to pass, to keep min_separation_km." }
        iterations: { type: integer }
        solve_time_ms: { type: number }
        horizon_orbits: { type: integer }
        period_s: { type: number }
        maneuver_orbits: { type: [integer, "null"], description: Orbits until every member holds its target; null when not within the horizon. }
        maneuver_days: { type: [number, "null"] }
        predicted_completion: { oneOf: [{ $ref: "#/components/schemas/Instant" }, { type: "null" }] }
        altitude_floor_km: { type: [number, "null"], description: "The altitude floor the plan is held above: the formation's, at least 151 km (1 km above where the atmosphere model ends)." }
        lowest_altitude_km: { type: [number, "null"], description: "The lowest mean altitude any satellite reaches (at the plan's end: mean a only falls)." }
        floor_limited: { type: array, items: { type: integer }, description: "Satellites (ids) whose altitude floor limits the plan." }
        lifetime_months: { type: [number, "null"], description: "The shortest time from the plan's end to re-entry (150 km) holding LOW_DRAG, in months of 30.44 days, at the expected solar activity: the density the plan was made with (Vallado's exponential profile times the drag estimate) carried from the plan's start by the solar cycle's expected course (cycle 25's maximum October 2024, 131-month period, a factor 10 in density from minimum to maximum)." }
        reentry_at: { oneOf: [{ $ref: "#/components/schemas/Instant" }, { type: "null" }], description: "The earliest expected re-entry (the satellite of lifetime_months): the plan's end plus its lifetime." }
        lifetime_after_maneuver_months: { type: [number, "null"], description: "The shortest time from the maneuver's end (predicted_completion) to re-entry, in months of 30.44 days; null when the maneuver does not end within the plan." }
        horizon_cut: { oneOf: [{ $ref: "#/components/schemas/HorizonCut" }, { type: "null" }], description: "When the atmosphere model's range cut the formation's horizon short (horizon_orbits is then the horizon planned)." }
        floor_until: { oneOf: [{ $ref: "#/components/schemas/FloorUntil" }, { type: "null" }], description: "When the altitude floor is held to the maneuver's end rather than the plan's." }
    SlotAllocation:
      type: object
      additionalProperties: false
      required: [taken, members, bottleneck_orbits, given_bottleneck_orbits, unchecked, given_maneuver_orbits, chosen_maneuver_orbits, gain_orbits, gain_days, minimum_orbits, plan]
      properties:
        taken: { type: string, enum: [chosen, given], description: "chosen: the allocation, whose plan settles strictly sooner; given: the given order is kept (it is the allocation, its plan settles no sooner, or it could not be planned: see unchecked)." }
        members:
          type: array
          description: Per member, in the given order.
          items:
            type: object
            additionalProperties: false
            required: [satellite_id, given_slot, slot, dtheta_f_deg, l, minimum_orbits]
            properties:
              satellite_id: { type: integer }
              given_slot: { type: integer, minimum: 1, description: "Its slot in the given order: slot k is the k-th member's target as written." }
              slot: { type: integer, minimum: 1, description: The slot it takes. }
              dtheta_f_deg: { type: number, description: "That slot's Δθ_f." }
              l: { type: integer, description: "That slot's ℓ." }
              minimum_orbits: { type: [number, "null"], description: "Its minimum time to that slot, alone against the chief; null when the Δa bounds forbid it." }
        bottleneck_orbits: { type: [number, "null"], description: "The latest minimum time of the assignment taken (a lower bound: the members share the chief's control); null when a member cannot reach its slot." }
        given_bottleneck_orbits: { type: [number, "null"], description: The same for the given order. }
        unchecked: { type: [string, "null"], description: "Why the allocation could not be planned (out of time, refused), when it could not; the given order is then taken." }
        given_maneuver_orbits: { type: [integer, "null"], description: Where the given order's plan settles; null when not within the horizon. }
        chosen_maneuver_orbits: { type: [integer, "null"], description: "Where the allocation's plan settles." }
        gain_orbits: { type: [integer, "null"], description: "Orbits the plan taken settles before the given order's; null when either never settles." }
        gain_days: { type: [number, "null"] }
        minimum_orbits: { type: array, items: { type: array, items: { type: [number, "null"] } }, description: "Pairwise minimum times, member × slot in the given order; null where the Δa bounds forbid it." }
        plan: { $ref: "#/components/schemas/PlanPreview" }
    PlanSummary:
      type: object
      additionalProperties: false
      required: [id, formation_id, created_at, epoch, status, created_by, accepted_stale_tracking, maneuver_orbits, period_s, predicted_completion]
      properties:
        id: { type: integer }
        formation_id: { type: integer }
        created_at: { $ref: "#/components/schemas/Instant" }
        epoch: { $ref: "#/components/schemas/Instant" }
        status: { type: string, description: The solver's status. }
        created_by: { type: [string, "null"], description: The operator (or scheduler) who made it, from the audit log. }
        requested_start: { type: [string, "null"], description: '"now", "next_command_window" or the instant asked for.' }
        accepted_stale_tracking: { type: boolean }
        maneuver_orbits: { type: [integer, "null"], description: Orbits until every member settles, null beyond the horizon. }
        period_s: { type: number }
        predicted_completion: { oneOf: [{ $ref: "#/components/schemas/Instant" }, { type: "null" }] }
    Plan:
      type: object
      required: [id, formation_id, created_at, epoch, status, input, result]
      properties:
        id: { type: integer }
        formation_id: { type: integer }
        created_at: { $ref: "#/components/schemas/Instant" }
        epoch: { $ref: "#/components/schemas/Instant" }
        status: { type: string }
        input:
          type: object
          required: [epoch, accepted_stale_tracking, chief_tracking_record_id, tracking_record_ids, reference_altitude_km, reference_inclination_deg, density_kg_m3, initial]
          properties:
            epoch: { $ref: "#/components/schemas/Instant", description: "The plan's start: every satellite was carried to it." }
            requested_start: { type: string, description: '"now", "next_command_window" or the instant asked for.' }
            accepted_stale_tracking: { type: boolean }
            objective: { $ref: "#/components/schemas/PlanObjective" }
            min_separation_km: { type: number, description: "The closest approach the plan was measured against (the formation's then)." }
            keep_apart: { type: boolean, description: "Whether the plan was held to it (the formation's keep_apart then)." }
            carried:
              type: array
              description: Each satellite's tracking and its mean state carried to the start, the chief first.
              items:
                type: object
                required: [satellite_id, tracking_record_id, tracking_epoch, tracking_age_s, a_m, e, inclination_deg, raan_deg, arg_latitude_deg, flown_command_plan_ids, effective_density_kg_m3, k3_m_per_s]
                properties:
                  satellite_id: { type: integer }
                  tracking_record_id: { type: integer }
                  tracking_epoch: { $ref: "#/components/schemas/Instant" }
                  tracking_age_s: { type: number, description: Age of the tracking when the plan was made. }
                  a_m: { type: number }
                  e: { type: number }
                  inclination_deg: { type: number }
                  raan_deg: { type: number }
                  arg_latitude_deg: { type: number }
                  flown_command_plan_ids: { type: array, items: { type: integer }, description: "The exported command plans whose commands it was carried with (elsewhere: the formation's default_attitude)." }
                  effective_density_kg_m3: { type: number, description: "The density with which the paper's k3 is the propagator's decay, at the carried a (times drag_factor when there is one)." }
                  k3_m_per_s: { type: number, description: "ȧ at u = 1 there; the model's times drag_factor when there is one." }
                  drag_factor: { $ref: "#/components/schemas/DragFactorUsed" }
                  fitted_a:
                    type: object
                    description: "The mean a the carry started from instead of the record's own: its latest drag estimate's fitted curve at the record's epoch, when that estimate's last measurement was this record and its drag factor is one plans fly (σ of f ≤ 0.05). Absent: the record's a."
                    required: [estimate_id, tracked_a_m, fitted_a_m, sigma_m, points_used]
                    properties:
                      estimate_id: { type: integer }
                      tracked_a_m: { type: number, description: The record's own mean a. }
                      fitted_a_m: { type: number, description: "The fitted mean a at the record's epoch, the carry's start." }
                      sigma_m: { type: number, description: Its 1-σ. }
                      points_used: { type: integer, description: The measurements of the fit. }
            chief_tracking_record_id: { type: integer }
            tracking_record_ids: { type: array, items: { type: integer } }
            reference_altitude_km: { type: number }
            reference_inclination_deg: { type: number }
            density_kg_m3: { type: number }
            initial:
              type: array
              items:
                type: object
                required: [satellite_id, dtheta_deg, da_m, draan_deg, target_dtheta_deg]
        result:
          type: object
          required: [status, objective, iterations, solve_time_ms, period_s, maneuver_orbits, predicted_completion, satellite_ids, u, node_orbits, dtheta_deg, da_m]
          properties:
            status: { type: string }
            objective: { type: number, description: "The LP's optimum: the paper's cost (input.objective l1) or the drag (min_time)." }
            paper_cost: { type: number, description: "The paper's L1 cost of this plan, whatever it minimized." }
            drag_orbits: { type: number, description: "Its drag Σ_p Σ_k h u [orbits]." }
            minimum_time: { $ref: "#/components/schemas/MinimumTime" }
            separations: { type: array, items: { $ref: "#/components/schemas/Separation" }, description: "Every pair's closest predicted approach." }
            kept_apart: { type: array, items: { type: array, items: { type: integer }, minItems: 2, maxItems: 2 }, description: "Pairs (satellite ids) held short of a place along the track they had no need to pass, to keep min_separation_km." }
            separation_bounds: { type: array, items: { $ref: "#/components/schemas/SeparationBound" }, description: "The bounds on pairs' relative Δθ the plan was made with (keep_apart): those carried from the formation's previous plan (carried_from_plan_id) and those it added. The next re-plan starts from them." }
            separation_bounds_dropped: { type: array, items: { $ref: "#/components/schemas/SeparationBound" }, description: "Bounds of the previous plan this plan did not carry, each with dropped_because." }
            pairs_too_close: { type: integer, minimum: 0, description: "Made to keep pairs apart, the pairs it still brings closer than min_separation_km: a scheduled re-plan plans with the bounds that fit rather than leave the fleet uncommanded (an alarm, DragfleetPlanPairsTooClose, says so); an operator's plan is refused instead. 0 otherwise." }
            crossing_gates:
              type: array
              description: "Crossings the targets need, held fast (keep_apart): the pair passes the other's place along the track between from and to, at least min_abs_da_m of Δa apart throughout (a pair deployed together leaves its shared place the same way)."
              items:
                type: object
                additionalProperties: false
                required: [satellite_id, other_satellite_id, from, to, min_abs_da_m]
                properties:
                  satellite_id: { type: integer }
                  other_satellite_id: { type: integer }
                  from: { $ref: "#/components/schemas/Instant" }
                  to: { $ref: "#/components/schemas/Instant" }
                  min_abs_da_m: { type: number }
            iterations: { type: integer }
            solve_time_ms: { type: number }
            period_s: { type: number }
            maneuver_orbits: { type: [integer, "null"] }
            predicted_completion: { oneOf: [{ $ref: "#/components/schemas/Instant" }, { type: "null" }] }
            satellite_ids: { type: array, items: { type: integer }, description: Rows of u, the chief first. }
            u: { type: array, items: { type: array, items: { type: number } }, description: "u per satellite per orbit." }
            node_orbits: { type: array, items: { type: number } }
            dtheta_deg: { type: array, items: { type: array, items: { type: number } }, description: "Predicted Δθ per member per node: the planned u flown by the mean-element model (J2 secular rates, each satellite's decay following altitude); the drift watch holds tracking against it." }
            da_m: { type: array, items: { type: array, items: { type: number } } }
            draan_deg: { type: array, items: { type: array, items: { type: number } } }
            lp_dtheta_deg: { type: array, items: { type: array, items: { type: number } }, description: "The LP's own Δθ (its constant-coefficient linear dynamics)." }
            lp_da_m: { type: array, items: { type: array, items: { type: number } } }
            lp_draan_deg: { type: array, items: { type: array, items: { type: number } }, description: "The LP's own ΔΩ (from the measured ΔΩ by k2 and the LP's Δa, with the LP's hold): with lp_dtheta_deg, the trajectory separations and crossings are found on (ψ = Δθ + ΔΩ cos i)." }
            altitude_floor_km: { type: number, description: "The altitude floor the plan was held above (the formation's, at least 151 km: 1 km above where the atmosphere model ends): every satellite's total drag within what takes it from its start down to the floor (mean a only falls, so its lowest altitude is at the plan's end)." }
            final_altitude_km: { type: array, items: { type: number }, description: "Where each satellite's mean altitude ends (its lowest over the plan), in satellite_ids order." }
            floor_limited: { type: array, items: { type: integer }, description: "Satellites (ids) whose altitude floor limits the plan." }
            lifetime_months: { type: array, items: { type: number }, description: "Months (30.44 days) from the plan's end to re-entry (150 km) holding LOW_DRAG, per satellite in satellite_ids order, at the expected solar activity: the density the plan was made with (Vallado's exponential profile times the satellite's drag estimate) carried from the plan's start by the solar cycle's expected course. Plans made before the solar cycle was counted hold the static atmosphere's." }
            reentry_at: { type: array, items: { oneOf: [{ $ref: "#/components/schemas/Instant" }, { type: "null" }] }, description: "When each satellite is expected to re-enter, in satellite_ids order: the plan's end plus lifetime_months; null where the lifetime is unbounded. Absent in plans made before it was counted." }
            lifetime_after_maneuver_months: { type: array, items: { type: [number, "null"] }, description: "Months (30.44 days) from the maneuver's end (predicted_completion) to reentry_at, per satellite in satellite_ids order: the plan flies LOW_DRAG in formation from there to its end, then the lifetime. Absent where the maneuver does not end within the plan, and in plans made before it was counted." }
            horizon_cut: { $ref: "#/components/schemas/HorizonCut" }
            floor_until: { $ref: "#/components/schemas/FloorUntil" }
    CommandPlan:
      type: object
      required: [id, formation_id, plan_id, state, start, end, created_at, created_by, placement, min_dwell_s, eclipse_margin_s, shadow_model, sun_model, satellites]
      properties:
        id: { type: integer }
        formation_id: { type: integer }
        plan_id: { type: integer }
        state: { type: string, enum: [draft, approved, on_board, replaced, outdated], description: "draft → approved (by a second operator) → on_board (exported) → replaced (when another is exported). A draft or approved plan whose plan is no longer the formation's latest, or whose formation or satellites changed after it was made, is outdated and can be neither approved nor exported." }
        start: { $ref: "#/components/schemas/Instant" }
        end: { $ref: "#/components/schemas/Instant" }
        created_at: { $ref: "#/components/schemas/Instant" }
        created_by: { type: string }
        approved_by: { type: [string, "null"] }
        approved_at: { oneOf: [{ $ref: "#/components/schemas/Instant" }, { type: "null" }] }
        exported_by: { type: [string, "null"] }
        exported_at: { oneOf: [{ $ref: "#/components/schemas/Instant" }, { type: "null" }] }
        replaced_by: { type: [integer, "null"], description: "The plan exported after it while it was on board (or approved after it while it was approved)." }
        replaced_at: { oneOf: [{ $ref: "#/components/schemas/Instant" }, { type: "null" }] }
        outdated_because: { type: string, description: "Why it no longer fits its formation (also on a plan on board, which stays on board)." }
        placement:
          type: object
          required: [mode]
          properties:
            mode: { type: string, enum: [eclipse_only, argument_of_latitude] }
            center_deg: { type: number }
        min_dwell_s: { type: number }
        eclipse_margin_s: { type: number }
        shadow_model: { type: string }
        sun_model: { type: string }
        satellites:
          type: array
          items:
            type: object
            required: [satellite_id, name, norad_id, tracking_record_id, commands, commands_count, high_drag_s, planned_high_drag_s, owed_high_drag_s, adjusted_passes, max_pass_drag_error, eclipses, passes]
            properties:
              satellite_id: { type: integer }
              name: { type: string }
              norad_id: { type: [integer, "null"] }
              tracking_record_id: { type: integer }
              tracking_epoch: { $ref: "#/components/schemas/Instant" }
              tracking_age_s: { type: number, description: Age of that tracking when the command plan was made. }
              low_drag_ratio: { type: number, description: "area_low/area_high: the u LOW_DRAG flies (HIGH_DRAG: 1); duty = (u − it)/(1 − it)." }
              drag_factor: { $ref: "#/components/schemas/DragFactorUsed" }
              commands:
                type: array
                items:
                  type: object
                  required: [time, command, orbit, duty]
                  properties:
                    time: { $ref: "#/components/schemas/Instant" }
                    command: { type: string, enum: [HIGH_DRAG, LOW_DRAG] }
                    orbit: { type: integer, description: "The plan's orbit number of the pass the command is issued in (1 = the first planned orbit)." }
                    duty: { type: number, minimum: 0, maximum: 1, description: "HIGH_DRAG fraction of the pass." }
              commands_count: { type: integer, description: Commands this window (a week by default). }
              high_drag_s: { type: number }
              planned_high_drag_s: { type: number }
              owed_high_drag_s: { type: number, description: "HIGH_DRAG time asked for that could not be flown by the end (dwell, eclipse)." }
              adjusted_passes: { type: integer }
              max_pass_drag_error: { type: number, description: "Largest |commanded − planned| / planned u over the other passes." }
              eclipses: { type: array, items: { $ref: "#/components/schemas/Interval" } }
              passes:
                type: array
                items:
                  type: object
                  required: [start, end, orbit, planned_u, commanded_u, adjusted]
                  properties:
                    start: { $ref: "#/components/schemas/Instant" }
                    end: { $ref: "#/components/schemas/Instant" }
                    orbit: { type: integer }
                    planned_u: { type: number }
                    commanded_u: { type: number }
                    adjusted: { type: boolean }
    Interval:
      type: object
      required: [start, end]
      properties:
        start: { $ref: "#/components/schemas/Instant" }
        end: { $ref: "#/components/schemas/Instant" }
    Job:
      type: object
      required: [id, formation_id, kind, slot, reason, state, attempts, max_attempts, run_after, error, plan_id, command_plan_id, created_at, started_at, finished_at]
      properties:
        id: { type: integer }
        formation_id: { type: integer }
        kind: { type: string, enum: [replan, command_plan] }
        slot: { $ref: "#/components/schemas/Instant" }
        reason: { type: string, enum: [schedule, drift, manual] }
        state: { type: string, enum: [queued, running, succeeded, failed] }
        attempts: { type: integer }
        max_attempts: { type: integer }
        run_after: { $ref: "#/components/schemas/Instant" }
        error: { type: [string, "null"] }
        plan_id: { type: [integer, "null"] }
        command_plan_id: { type: [integer, "null"] }
        created_at: { $ref: "#/components/schemas/Instant" }
        started_at: { oneOf: [{ $ref: "#/components/schemas/Instant" }, { type: "null" }] }
        finished_at: { oneOf: [{ $ref: "#/components/schemas/Instant" }, { type: "null" }] }
        lease_owner: { type: [string, "null"] }
        lease_expires_at: { oneOf: [{ $ref: "#/components/schemas/Instant" }, { type: "null" }] }
    AuditEntry:
      type: object
      required: [id, at, actor, action, subject_kind, subject_id, detail]
      properties:
        id: { type: integer }
        at: { $ref: "#/components/schemas/Instant" }
        actor: { type: string }
        action: { type: string, description: "satellite.create / update, tracking.ingest / quarantine / release, formation.create / update / drift, plan.create, command_plan.create / approve / export / replace, job.queue, account.create / update, token.create / revoke, session.open / close, alarm.acknowledge, satellite.drag_estimate (entries of earlier releases keep their words, e.g. command_plan.supersede)" }
        subject_kind: { type: string, enum: [command_plan, plan, formation, satellite, account] }
        subject_id: { type: integer }
        detail: {}
    AlarmList:
      type: object
      required: [generated_at, alarms]
      additionalProperties: false
      properties:
        generated_at: { $ref: "#/components/schemas/Instant" }
        alarms: { type: array, items: { $ref: "#/components/schemas/Alarm" }, description: "Critical first, then the oldest (by since) first." }
    Alarm:
      type: object
      required: [key, rule, severity, subject, message, since, acknowledged]
      additionalProperties: false
      properties:
        key: { type: string, description: "Stable for the condition and its subject: tracking_stale:satellite:12, tracking_too_old:satellite:12, drift:formation:3, job_failed:formation:3:replan, jobs_overdue:formation:3:command_plan, command_plan_running_out:formation:3, command_plan_ended:formation:3, uplink_overdue:formation:3." }
        rule: { type: string, description: "The Prometheus rule of the same condition (DragfleetTrackingStale, …)." }
        severity: { type: string, enum: [critical, warning], description: "The rule's severity (page is critical)." }
        subject:
          type: object
          required: [kind, id, name]
          additionalProperties: false
          properties:
            kind: { type: string, enum: [satellite, formation] }
            id: { type: integer }
            name: { type: string }
        message: { type: string, description: What holds, with its figures. }
        since: { $ref: "#/components/schemas/Instant", description: "When the condition started (with the key, the occurrence an acknowledgement names)." }
        acknowledged:
          oneOf:
            - type: "null"
            - { $ref: "#/components/schemas/AlarmAcknowledgement" }
    AlarmAcknowledgement:
      type: object
      required: [by, at, comment]
      additionalProperties: false
      properties:
        by: { type: string }
        at: { $ref: "#/components/schemas/Instant" }
        comment: { type: [string, "null"] }
    AlarmAcknowledgeInput:
      type: object
      additionalProperties: false
      properties:
        comment: { type: [string, "null"], maxLength: 500, description: "Why, or what is being done about it: one line of printable text (trimmed; blank is none)." }
    FleetEntry:
      type: object
      required: [satellite_id, name, norad_id, latest_tracking_epoch, tracking_age_s, mean_altitude_km, decay_rate_m_per_day, attitude]
      properties:
        satellite_id: { type: integer }
        name: { type: string }
        norad_id: { type: [integer, "null"] }
        latest_tracking_epoch: { oneOf: [{ $ref: "#/components/schemas/Instant" }, { type: "null" }] }
        tracking_age_s: { type: [number, "null"] }
        mean_altitude_km: { type: [number, "null"] }
        decay_rate_m_per_day: { type: [number, "null"] }
        attitude:
          oneOf:
            - type: "null"
            - type: object
              required: [mode, since, command_plan_id]
              properties:
                mode: { type: string, enum: [HIGH_DRAG, LOW_DRAG] }
                since: { $ref: "#/components/schemas/Instant" }
                command_plan_id: { type: integer }
    FleetWeek:
      type: object
      required: [now, from, to, satellites]
      properties:
        now: { $ref: "#/components/schemas/Instant" }
        from: { $ref: "#/components/schemas/Instant" }
        to: { $ref: "#/components/schemas/Instant" }
        satellites:
          type: array
          items:
            type: object
            required: [satellite_id, name, norad_id, formation_id, formation, default_attitude, windows, attitude_now, next_switch, on_board_until]
            properties:
              satellite_id: { type: integer }
              name: { type: string }
              norad_id: { type: [integer, "null"] }
              formation_id: { type: [integer, "null"] }
              formation: { type: [string, "null"] }
              default_attitude: { oneOf: [{ type: "null" }, { type: string, enum: [HIGH_DRAG, LOW_DRAG] }] }
              windows:
                type: array
                items:
                  type: object
                  required: [command_plan_id, state, start, end, spans]
                  properties:
                    command_plan_id: { type: integer }
                    state: { type: string, enum: [on_board, approved, outdated] }
                    start: { $ref: "#/components/schemas/Instant" }
                    end: { $ref: "#/components/schemas/Instant" }
                    outdated_because: { type: string }
                    spans:
                      type: array
                      items:
                        type: object
                        required: [start, end, mode, command_plan_id]
                        properties:
                          start: { $ref: "#/components/schemas/Instant" }
                          end: { $ref: "#/components/schemas/Instant" }
                          mode: { type: string, enum: [HIGH_DRAG, LOW_DRAG] }
                          command_plan_id: { type: integer }
              attitude_now:
                oneOf:
                  - type: "null"
                  - type: object
                    required: [mode, since, command_plan_id]
                    properties:
                      mode: { type: string, enum: [HIGH_DRAG, LOW_DRAG] }
                      since: { $ref: "#/components/schemas/Instant" }
                      command_plan_id: { type: integer }
              next_switch:
                oneOf:
                  - type: "null"
                  - type: object
                    required: [time, mode, command_plan_id]
                    properties:
                      time: { $ref: "#/components/schemas/Instant" }
                      mode: { type: string, enum: [HIGH_DRAG, LOW_DRAG] }
                      command_plan_id: { type: integer }
              on_board_until: { oneOf: [{ $ref: "#/components/schemas/Instant" }, { type: "null" }] }
    History:
      type: object
      required: [formation_id, from, to, members]
      properties:
        formation_id: { type: integer }
        from: { $ref: "#/components/schemas/Instant" }
        to: { $ref: "#/components/schemas/Instant" }
        members:
          type: array
          items:
            type: object
            required: [satellite_id, points]
            properties:
              satellite_id: { type: integer }
              points:
                type: array
                items:
                  type: object
                  required: [epoch, dtheta_deg, draan_deg, da_m, distance_km]
                  properties:
                    epoch: { $ref: "#/components/schemas/Instant" }
                    dtheta_deg: { type: number }
                    draan_deg: { type: number }
                    da_m: { type: number }
                    distance_km: { type: number }
    Feasibility:
      type: object
      required: [altitude_km, inclination_deg, period_s, density_kg_m3, k1_rad_per_m_s, k2_rad_per_m_s, k3_m_per_s, k4, draan_per_revolution_deg, decay_per_orbit_full_drag_m, differential_decay_per_orbit_m]
      properties:
        altitude_km: { type: number }
        inclination_deg: { type: number }
        period_s: { type: number }
        density_kg_m3: { type: number }
        k1_rad_per_m_s: { type: number }
        k2_rad_per_m_s: { type: number }
        k3_m_per_s: { type: number }
        k4: { type: number }
        draan_per_revolution_deg: { type: number }
        decay_per_orbit_full_drag_m: { type: number }
        differential_decay_per_orbit_m: { type: number }
        target:
          type: object
          description: "The target's reachable ΔΩ_f = k4 (Δθ_f + 2πℓ) and the analytic bang-bang minimum maneuver time from rest to rest (a lower bound for any plan)."
          required: [target_dtheta_deg, draan_f_deg, reachable, time_s, orbits, days, peak_abs_da_km, reaches_da_bound]
          properties:
            target_dtheta_deg: { type: number }
            draan_f_deg: { type: number }
            reachable: { type: boolean }
            time_s: { type: [number, "null"] }
            orbits: { type: [number, "null"] }
            days: { type: [number, "null"] }
            peak_abs_da_km: { type: [number, "null"] }
            reaches_da_bound: { type: boolean }
