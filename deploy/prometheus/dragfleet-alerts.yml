# Prometheus alerting rules for dragfleet: what an operator must be woken for (severity "page")
# and what must be looked at within the working day (severity "warning").
#
# Load it with `rule_files: [dragfleet-alerts.yml]` and scrape dragfleet's /metrics as the job
# "dragfleet", sending a viewer's token:
#
#   scrape_configs:
#     - job_name: dragfleet
#       authorization: { credentials_file: /etc/prometheus/dragfleet.token }
#       static_configs: [{ targets: ["dragfleet:8080"] }]
#
# The state gauges (dragfleet_satellite_*, dragfleet_formation_*, dragfleet_jobs*) are read from
# the database at each scrape, so every process on one database reports the same state: scrape
# one, or let Alertmanager group the duplicates. The rules compare instants with Prometheus'
# time(), which is the service clock unless dragfleet runs on a drill clock.
# Checked by `promtool check rules` and `promtool test rules dragfleet-alerts.test.yml` in CI, and
# by server/tests/alert_rules.rs (fields present, every metric one that dragfleet exports).
groups:
  - name: dragfleet-service
    rules:
      - alert: DragfleetDown
        expr: up{job="dragfleet"} == 0
        for: 5m
        labels:
          severity: page
        annotations:
          summary: "dragfleet {{ $labels.instance }} does not answer its scrape"
          description: "Prometheus has not scraped /metrics of {{ $labels.instance }} for 5 minutes: the service is down, unreachable, or refuses the scrape's token. Nothing plans, schedules or ingests tracking through it."
      - alert: DragfleetStateUnreadable
        expr: dragfleet_state_readable == 0
        for: 5m
        labels:
          severity: page
        annotations:
          summary: "dragfleet {{ $labels.instance }} cannot read its database"
          description: "The state gauges could not be read from the database for 5 minutes (see /readyz and the service's log); the tracking, drift, job and command-plan alerts are blind meanwhile."
      - alert: DragfleetHTTP5xx
        expr: |
          sum by (job, instance) (rate(dragfleet_http_requests_total{status=~"5.."}[5m]))
            / sum by (job, instance) (rate(dragfleet_http_requests_total[5m])) > 0.05
        for: 10m
        labels:
          severity: warning
        annotations:
          summary: "dragfleet {{ $labels.instance }} answers {{ $value | humanizePercentage }} of requests with 5xx"
          description: "More than 5% of requests have failed with a 5xx status for 10 minutes (503 is a busy planner or a passed request deadline, 500 a fault: see the log)."

  - name: dragfleet-tracking
    rules:
      # Plans and command plans refuse tracking older than max_tracking_age_h (72 h by default,
      # dragfleet_tracking_age_limit_seconds): a warning a day before, a page at the limit, when
      # the nightly re-plan and the weekly command plan start failing.
      - alert: DragfleetTrackingStale
        expr: dragfleet_satellite_tracking_age_seconds > on (job, instance) group_left () (dragfleet_tracking_age_limit_seconds - 86400)
        for: 15m
        labels:
          severity: warning
        annotations:
          summary: "tracking of {{ $labels.satellite }} is {{ $value | humanizeDuration }} old"
          description: "The latest tracking of {{ $labels.satellite }}{{ with $labels.norad_id }} (NORAD {{ . }}){{ end }} is within a day of the age past which plans and command plans refuse it. Check the tracking provider's feed."
      - alert: DragfleetTrackingTooOldToPlan
        expr: dragfleet_satellite_tracking_age_seconds >= on (job, instance) group_left () dragfleet_tracking_age_limit_seconds
        for: 15m
        labels:
          severity: page
        annotations:
          summary: "tracking of {{ $labels.satellite }} is too old to plan from ({{ $value | humanizeDuration }})"
          description: "Scheduled re-plans and command plans of {{ $labels.satellite }}'s formation are refused until fresh tracking arrives (an operator may plan with accept_stale_tracking)."

  - name: dragfleet-formations
    rules:
      - alert: DragfleetDriftFlagRaised
        expr: dragfleet_formation_drift_flag == 1
        for: 30m
        labels:
          severity: warning
        annotations:
          summary: "formation {{ $labels.formation }} departs from its plan"
          description: "The drift watch flagged formation {{ $labels.formation }} (id {{ $labels.formation_id }}) 30 minutes ago and no plan has cleared it: tracking departs from the latest plan's prediction by more than its thresholds. The re-plan it queued has not stored a plan; see the formation's drift and its jobs."
      - alert: DragfleetJobFailed
        expr: dragfleet_jobs_failed_since_success > 0
        # One scrape after another: a failure is terminal, so there is nothing to wait out.
        for: 1m
        labels:
          severity: warning
        annotations:
          summary: "{{ $labels.kind }} job of {{ $labels.formation }} failed"
          description: "{{ $value }} {{ $labels.kind }} job(s) of formation {{ $labels.formation }} failed after their attempts and no later one succeeded (GET /api/v1/jobs shows the error; POST /api/v1/jobs queues another)."
      - alert: DragfleetJobsOverdue
        expr: dragfleet_jobs_overdue > 0
        for: 15m
        labels:
          severity: warning
        annotations:
          summary: "{{ $labels.kind }} jobs of {{ $labels.formation }} are overdue"
          description: "{{ $value }} queued {{ $labels.kind }} job(s) of formation {{ $labels.formation }} have been overdue (past their run_after by more than 15 minutes' grace) for another 15 minutes and no worker ran them: the scheduler is off (DRAGFLEET_SCHEDULER), stuck, or starved of planner slots."

      - alert: DragfleetPlanPairsTooClose
        expr: dragfleet_formation_plan_pairs_too_close > 0
        # A stored plan does not change: nothing to wait out.
        for: 1m
        labels:
          severity: warning
        annotations:
          summary: "the newest plan of {{ $labels.formation }} brings {{ $value }} pair(s) too close"
          description: "No plan from where the satellites of formation {{ $labels.formation }} are kept every pair apart (keep_apart), so the scheduled re-plan planned with the bounds that fit: its closest approaches name the pairs and orbits under min_separation_km. Change the targets or widen da_min_km / da_max_km before approving its commands."

  - name: dragfleet-commands
    rules:
      - alert: DragfleetCommandPlanRunningOut
        expr: |
          dragfleet_formation_command_plan_end_timestamp_seconds - time() < 2 * 86400
            and dragfleet_formation_command_plan_end_timestamp_seconds - time() > 0
        for: 10m
        labels:
          severity: warning
        annotations:
          summary: "commands on board of {{ $labels.formation }} run out in {{ $value | humanizeDuration }}"
          description: "The command plan on board of formation {{ $labels.formation }} ends within two days. Have the next one approved and exported before it ends (a plan from next_command_window, and its command plan, can be made ahead)."
      - alert: DragfleetCommandPlanEnded
        expr: dragfleet_formation_command_plan_end_timestamp_seconds - time() <= 0
        for: 6h
        labels:
          severity: page
        annotations:
          summary: "commands on board of {{ $labels.formation }} ran out"
          description: "The command plan on board of formation {{ $labels.formation }} ended more than 6 hours ago and none has been exported since: its satellites hold the formation's default attitude and the formation is not steered."
      - alert: DragfleetUplinkOverdue
        expr: time() - dragfleet_formation_next_uplink_due_timestamp_seconds > 0
        for: 1h
        labels:
          severity: warning
        annotations:
          summary: "uplink of {{ $labels.formation }}'s next command plan is overdue"
          description: "The next command plan of formation {{ $labels.formation }} was due on board an hour ago or more (the end of the plan on board, or the start of the approved plan waiting): commands before its uplink are lost. Approve and export it."
