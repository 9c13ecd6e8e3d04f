-- Approving a command plan no longer displaces the one on board: a formation has at most one
-- approved plan waiting for uplink and, separately, at most one on board ("exported").
DROP INDEX command_plans_one_current;
CREATE UNIQUE INDEX command_plans_one_approved ON command_plans (formation_id) WHERE state = 'approved';
CREATE UNIQUE INDEX command_plans_one_on_board ON command_plans (formation_id) WHERE state = 'exported';
