# promtool test rules dragfleet-alerts.test.yml: when each alert fires and when it does not, on
# series made up for the purpose (instants are seconds from 0, which is time() at the start). The
# expected annotations are the rules' templates rendered with these series (the durations in
# them follow from the series: 50 h + 20 min is "2d 2h 20m 0s").
rule_files:
  - dragfleet-alerts.yml
evaluation_interval: 1m
tests:
  - name: a target down for 5 minutes pages
    interval: 1m
    input_series:
      - series: 'up{job="dragfleet", instance="a:8080"}'
        values: '0x10'
    alert_rule_test:
      - eval_time: 4m
        alertname: DragfleetDown
        exp_alerts: []
      - eval_time: 6m
        alertname: DragfleetDown
        exp_alerts:
          - exp_labels: { severity: page, job: dragfleet, instance: "a:8080" }
            exp_annotations:
              summary: "dragfleet a:8080 does not answer its scrape"
              description: "Prometheus has not scraped /metrics of a:8080 for 5 minutes: the service is down, unreachable, or refuses the scrape's token. Nothing plans, schedules or ingests tracking through it."

  - name: tracking past a day before the limit warns, at the limit pages
    interval: 1m
    input_series:
      # The default limit, 72 h; the age starts at 50 h and grows a minute a minute.
      - series: 'dragfleet_tracking_age_limit_seconds{job="dragfleet", instance="a:8080"}'
        values: '259200x1500'
      - series: 'dragfleet_satellite_tracking_age_seconds{job="dragfleet", instance="a:8080", satellite="cube-a", norad_id="70001"}'
        values: '180000+60x1500'
    alert_rule_test:
      - eval_time: 20m
        alertname: DragfleetTrackingStale
        exp_alerts:
          - exp_labels: { severity: warning, job: dragfleet, instance: "a:8080", satellite: cube-a, norad_id: "70001" }
            exp_annotations:
              summary: "tracking of cube-a is 2d 2h 20m 0s old"
              description: "The latest tracking of cube-a (NORAD 70001) is within a day of the age past which plans and command plans refuse it. Check the tracking provider's feed."
      - eval_time: 20m
        alertname: DragfleetTrackingTooOldToPlan
        exp_alerts: []
      # 72 h is reached after 22 h (79,200 s at one second a second), then 15 minutes.
      - eval_time: 1340m
        alertname: DragfleetTrackingTooOldToPlan
        exp_alerts:
          - exp_labels: { severity: page, job: dragfleet, instance: "a:8080", satellite: cube-a, norad_id: "70001" }
            exp_annotations:
              summary: "tracking of cube-a is too old to plan from (3d 0h 20m 0s)"
              description: "Scheduled re-plans and command plans of cube-a's formation are refused until fresh tracking arrives (an operator may plan with accept_stale_tracking)."

  - name: an unmade-good job failure warns at once, and clears when a later job succeeds
    interval: 1m
    input_series:
      - series: 'dragfleet_jobs_failed_since_success{job="dragfleet", instance="a:8080", formation="pair", formation_id="1", kind="replan"}'
        values: '1x5 0x5'
    alert_rule_test:
      - eval_time: 2m
        alertname: DragfleetJobFailed
        exp_alerts:
          - exp_labels: { severity: warning, job: dragfleet, instance: "a:8080", formation: pair, formation_id: "1", kind: replan }
            exp_annotations:
              summary: "replan job of pair failed"
              description: "1 replan job(s) of formation pair failed after their attempts and no later one succeeded (GET /api/v1/jobs shows the error; POST /api/v1/jobs queues another)."
      - eval_time: 8m
        alertname: DragfleetJobFailed
        exp_alerts: []

  - name: commands on board that end within two days warn, and page 6 h after they ended
    interval: 1m
    input_series:
      # The plan on board ends at 1 day.
      - series: 'dragfleet_formation_command_plan_end_timestamp_seconds{job="dragfleet", instance="a:8080", formation="pair", formation_id="1"}'
        values: '86400x2000'
    alert_rule_test:
      - eval_time: 12h
        alertname: DragfleetCommandPlanRunningOut
        exp_alerts:
          - exp_labels: { severity: warning, job: dragfleet, instance: "a:8080", formation: pair, formation_id: "1" }
            exp_annotations:
              summary: "commands on board of pair run out in 12h 0m 0s"
              description: "The command plan on board of formation pair ends within two days. Have the next one approved and exported before it ends (a plan from next_command_window, and its command plan, can be made ahead)."
      - eval_time: 12h
        alertname: DragfleetCommandPlanEnded
        exp_alerts: []
      - eval_time: 29h
        alertname: DragfleetCommandPlanEnded
        exp_alerts: []
      - eval_time: 31h
        alertname: DragfleetCommandPlanEnded
        exp_alerts:
          - exp_labels: { severity: page, job: dragfleet, instance: "a:8080", formation: pair, formation_id: "1" }
            exp_annotations:
              summary: "commands on board of pair ran out"
              description: "The command plan on board of formation pair ended more than 6 hours ago and none has been exported since: its satellites hold the formation's default attitude and the formation is not steered."
      - eval_time: 31h
        alertname: DragfleetCommandPlanRunningOut
        exp_alerts: []

  - name: an uplink an hour past due warns
    interval: 1m
    input_series:
      # Due at 1 h.
      - series: 'dragfleet_formation_next_uplink_due_timestamp_seconds{job="dragfleet", instance="a:8080", formation="pair", formation_id="1"}'
        values: '3600x200'
    alert_rule_test:
      - eval_time: 100m
        alertname: DragfleetUplinkOverdue
        exp_alerts: []
      - eval_time: 130m
        alertname: DragfleetUplinkOverdue
        exp_alerts:
          - exp_labels: { severity: warning, job: dragfleet, instance: "a:8080", formation: pair, formation_id: "1" }
            exp_annotations:
              summary: "uplink of pair's next command plan is overdue"
              description: "The next command plan of formation pair was due on board an hour ago or more (the end of the plan on board, or the start of the approved plan waiting): commands before its uplink are lost. Approve and export it."

  - name: a newest plan that brings pairs too close warns at once
    interval: 1m
    input_series:
      - series: 'dragfleet_formation_plan_pairs_too_close{job="dragfleet", instance="a:8080", formation="pair", formation_id="1"}'
        values: '0x10 2x10'
    alert_rule_test:
      - eval_time: 9m
        alertname: DragfleetPlanPairsTooClose
        exp_alerts: []
      - eval_time: 15m
        alertname: DragfleetPlanPairsTooClose
        exp_alerts:
          - exp_labels: { severity: warning, job: dragfleet, instance: "a:8080", formation: pair, formation_id: "1" }
            exp_annotations:
              summary: "the newest plan of pair brings 2 pair(s) too close"
              description: "No plan from where the satellites of formation pair are kept every pair apart (keep_apart), so the scheduled re-plan planned with the bounds that fit: its closest approaches name the pairs and orbits under min_separation_km. Change the targets or widen da_min_km / da_max_km before approving its commands."

  - name: a raised drift flag warns after 30 minutes
    interval: 1m
    input_series:
      - series: 'dragfleet_formation_drift_flag{job="dragfleet", instance="a:8080", formation="pair", formation_id="1"}'
        values: '1x40'
    alert_rule_test:
      - eval_time: 20m
        alertname: DragfleetDriftFlagRaised
        exp_alerts: []
      - eval_time: 35m
        alertname: DragfleetDriftFlagRaised
        exp_alerts:
          - exp_labels: { severity: warning, job: dragfleet, instance: "a:8080", formation: pair, formation_id: "1" }
            exp_annotations:
              summary: "formation pair departs from its plan"
              description: "The drift watch flagged formation pair (id 1) 30 minutes ago and no plan has cleared it: tracking departs from the latest plan's prediction by more than its thresholds. The re-plan it queued has not stored a plan; see the formation's drift and its jobs."

  - name: more than 5% of requests answered 5xx for 10 minutes warns
    interval: 1m
    input_series:
      # 60 requests a minute answered 200 and 6 answered 500: 6/66 = 9.1% of them.
      - series: 'dragfleet_http_requests_total{job="dragfleet", instance="a:8080", method="GET", route="/api/v1/fleet", status="200"}'
        values: '0+60x30'
      - series: 'dragfleet_http_requests_total{job="dragfleet", instance="a:8080", method="GET", route="/api/v1/fleet", status="500"}'
        values: '0+6x30'
      # Another instance with 1 in 61 (1.6%): below the threshold.
      - series: 'dragfleet_http_requests_total{job="dragfleet", instance="b:8080", method="GET", route="/api/v1/fleet", status="200"}'
        values: '0+60x30'
      - series: 'dragfleet_http_requests_total{job="dragfleet", instance="b:8080", method="GET", route="/api/v1/fleet", status="503"}'
        values: '0+1x30'
    alert_rule_test:
      - eval_time: 8m
        alertname: DragfleetHTTP5xx
        exp_alerts: []
      - eval_time: 20m
        alertname: DragfleetHTTP5xx
        exp_alerts:
          - exp_labels: { severity: warning, job: dragfleet, instance: "a:8080" }
            exp_annotations:
              summary: "dragfleet a:8080 answers 9.091% of requests with 5xx"
              description: "More than 5% of requests have failed with a 5xx status for 10 minutes (503 is a busy planner or a passed request deadline, 500 a fault: see the log)."

  - name: a database the scrape cannot read pages after 5 minutes
    interval: 1m
    input_series:
      - series: 'dragfleet_state_readable{job="dragfleet", instance="a:8080"}'
        values: '1x3 0x10'
    alert_rule_test:
      - eval_time: 6m
        alertname: DragfleetStateUnreadable
        exp_alerts: []
      - eval_time: 10m
        alertname: DragfleetStateUnreadable
        exp_alerts:
          - exp_labels: { severity: page, job: dragfleet, instance: "a:8080" }
            exp_annotations:
              summary: "dragfleet a:8080 cannot read its database"
              description: "The state gauges could not be read from the database for 5 minutes (see /readyz and the service's log); the tracking, drift, job and command-plan alerts are blind meanwhile."
