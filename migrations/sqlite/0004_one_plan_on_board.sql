-- At most one approved or exported (on board) command plan per formation, whatever the
-- concurrency of approvals.
CREATE UNIQUE INDEX command_plans_one_current ON command_plans (formation_id)
    WHERE state IN ('approved', 'exported');
