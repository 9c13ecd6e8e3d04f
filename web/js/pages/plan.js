// Plan: u per satellite per orbit and the solver's figures; the weekly command plans (HIGH/LOW
// drag per satellite, eclipses shaded) with their approve and export buttons and audit trail.

import { ApiError, api } from '../api.js';
import { chart, joinSeries } from '../charts.js';
import { badge, busy, errorBox, facts, flash, h, replace, section, table } from '../dom.js';
import { duration, mode, num, plural, relative, sci, toSeconds, utc } from '../format.js';
import { formationPicker, nodeTimes } from '../formations.js';
import { href, setParams } from '../routes.js';
import { guard, isSignedInAs, requireRole, roleProblem, session } from '../session.js';

/** Command plan states (openapi.yaml CommandPlan.state) in words, with their badge kind. */
const STATES = {
  draft: ['draft', 'neutral'],
  approved: ['approved', 'ok'],
  on_board: ['on board', 'high'],
  replaced: ['replaced', 'neutral'],
  outdated: ['outdated', 'warn'],
};

function stateBadge(cp) {
  const [text, kind] = STATES[cp.state] || [cp.state, 'neutral'];
  return badge(text, kind, cp.outdated_because || undefined);
}

/**
 * A refusal because of stale tracking (422, field "tracking") shown as a warning with an explicit
 * "accept stale tracking" checkbox; other errors as errors. Returns the checkbox's state reader.
 */
function staleTrackingGuard(id) {
  const checkbox = h('input', { type: 'checkbox', id, name: id });
  const wrap = h('div', { class: 'stale-accept', hidden: true }, h('label', { for: id }, checkbox, ' Accept stale tracking (recorded with what is made; plan from it anyway)'));
  return {
    element: wrap,
    accepted: () => !wrap.hidden && checkbox.checked,
    /** Show err in box; true when it was the stale-tracking refusal. */
    show(box, err, context) {
      if (err && err.field === 'tracking' && err.status === 422) {
        wrap.hidden = false;
        replace(
          box,
          h(
            'div',
            { class: 'flag flag-warn', role: 'alert' },
            badge('tracking stale', 'warn'),
            ` ${context}: ${err.detail || err.title}`,
            h('p', {}, 'Upload newer tracking, or tick “Accept stale tracking” and try again.')
          )
        );
        return true;
      }
      replace(box, errorBox(err, context));
      return false;
    },
  };
}
const EXPORTS = [
  ['json', 'JSON', 'json'],
  ['csv', 'CSV', 'csv'],
  ['openmct', 'Open MCT', 'json'],
];

export async function render(root, params) {
  // A command plan linked from elsewhere (the fleet's attitude column) names its formation.
  if (params.command_plan && !params.formation) {
    try {
      const cp = await api(`/api/v1/command-plans/${Number(params.command_plan)}`);
      params = { ...params, formation: String(cp.formation_id) };
    } catch (e) {
      root.append(errorBox(e, `Command plan #${params.command_plan} could not be loaded`));
    }
  }
  const picked = await formationPicker(root, params, 'plan', 'formation');
  if (!picked || !picked.formation) return;
  const formation = picked.formation;
  const fid = formation.id;
  const sats = await api('/api/v1/satellites').catch(() => []);
  const names = new Map(sats.map((s) => [s.id, s.name]));
  const satName = (sid) => names.get(sid) || `satellite #${sid}`;
  const state = { formation: fid, plan: params.plan ? Number(params.plan) : undefined, command_plan: params.command_plan ? Number(params.command_plan) : undefined };
  const remember = () => setParams(state);

  // Plans.
  const plansBox = h('div');
  const planDetail = h('div');
  const runStatus = h('div', { 'aria-live': 'polite' });
  const runButton = guard(h('button', { type: 'button', class: 'primary', id: 'run-planner' }, 'Run the planner'), 'running the planner', 'operator');
  const nextWindow = formation.schedule && formation.schedule.next_command_plan;
  const startChoice = h(
    'fieldset',
    { class: 'start-choice' },
    h('legend', {}, 'Plan from'),
    h('label', {}, h('input', { type: 'radio', name: 'plan-start', value: 'now', checked: true, id: 'plan-start-now' }), ' now'),
    h(
      'label',
      {},
      h('input', { type: 'radio', name: 'plan-start', value: 'next_command_window', id: 'plan-start-next' }),
      ` the start of the next command window${nextWindow ? ` (${utc(nextWindow)}, ${relative(nextWindow)})` : ''}`
    )
  );
  const planStale = staleTrackingGuard('plan-accept-stale');
  root.append(
    section(
      'Plans',
      h('p', { class: 'hint' }, 'A plan starts at the stated instant from each satellite’s latest tracking, carried forward with the attitude that was on board. Plans are stored unchanged; the nightly job runs the same planner.'),
      h('div', { class: 'row' }, startChoice, planStale.element, runButton),
      runStatus,
      plansBox
    ),
    planDetail
  );
  let plans = [];
  const showPlans = async () => {
    try {
      plans = await api(`/api/v1/formations/${fid}/plans`);
    } catch (e) {
      replace(plansBox, errorBox(e, 'The plans could not be loaded'));
      return;
    }
    replace(
      plansBox,
      table(
        [
          { label: 'Plan', cell: (p) => h('a', { href: href('plan', { formation: fid, plan: p.id }), 'aria-current': p.id === selectedPlan()?.id ? 'true' : null }, `#${p.id}`) },
          { label: 'Created (UTC)', cell: (p) => utc(p.created_at) },
          { label: 'Starts (UTC)', cell: (p) => h('span', {}, utc(p.epoch), p.requested_start === 'next_command_window' ? h('span', { class: 'muted' }, ' (next command window)') : null) },
          {
            label: 'Tracking',
            cell: (p) => (p.accepted_stale_tracking ? badge('stale tracking accepted', 'warn', 'the operator accepted tracking older than the limit') : badge('within the limit', 'neutral')),
          },
          { label: 'Solver', cell: (p) => badge(p.status, p.status === 'solved' ? 'ok' : 'warn') },
          { label: 'Maneuver', num: true, cell: (p) => (p.maneuver_orbits === null ? 'beyond horizon' : num(p.maneuver_orbits, 0, 'orbits')) },
          { label: 'Predicted completion (UTC)', cell: (p) => utc(p.predicted_completion) },
        ],
        plans,
        { caption: 'Plans of this formation, newest first', empty: 'No plans yet: run the planner.' }
      )
    );
  };
  // The list holds summaries; a plan's body is read by its id when it is shown.
  const selectedPlan = () => plans.find((p) => p.id === state.plan) || plans[0];
  const fullPlans = new Map();
  const loadPlan = async (id) => {
    if (!fullPlans.has(id)) fullPlans.set(id, await api(`/api/v1/plans/${id}`));
    return fullPlans.get(id);
  };
  runButton.addEventListener('click', () =>
    busy(runButton, async () => {
      runButton.textContent = 'Planning…';
      replace(runStatus, h('p', { role: 'status' }, 'The planner is running; large formations take a while.'));
      try {
        requireRole('running the planner', 'operator');
        const start = startChoice.querySelector('input:checked').value;
        const p = await api(`/api/v1/formations/${fid}/plans`, { method: 'POST', json: { start, accept_stale_tracking: planStale.accepted() } });
        state.plan = p.id;
        fullPlans.set(p.id, p);
        remember();
        flash(
          runStatus,
          `Plan #${p.id} stored (${p.result.status}, ${num(p.result.solve_time_ms, 0, 'ms')}), starting ${utc(p.epoch)}.`,
          p.input.accepted_stale_tracking ? ' Made from stale tracking (accepted).' : ''
        );
        await showPlans();
        await showPlan();
        await refresh();
      } catch (e) {
        planStale.show(runStatus, e, 'The planner did not produce a plan');
      }
    })
  );
  const showPlan = async () => {
    const chosen = selectedPlan();
    if (!chosen) {
      replace(planDetail);
      return;
    }
    let p;
    try {
      p = await loadPlan(chosen.id);
    } catch (e) {
      replace(planDetail, errorBox(e, `Plan #${chosen.id} could not be loaded`));
      return;
    }
    replace(planDetail);
    const r = p.result;
    const inp = p.input;
    const detail = section(`Plan #${p.id}`);
    planDetail.append(detail);
    detail.append(
      h(
        'div',
        { class: 'grid2' },
        facts([
          ['Solver status', badge(r.status, r.status === 'solved' ? 'ok' : 'warn')],
          ['Minimized', inp.objective === 'min_time' ? 'minimum time, then least drag' : "the paper's cost (L1)"],
          ['Objective', `${sci(r.objective, 6)}${inp.objective === 'min_time' ? ' (drag, orbits)' : ''}`],
          ...(r.minimum_time
            ? [
                ['Earliest arrival', `orbit ${num(r.minimum_time.arrival_orbits, 0)} (${utc(r.minimum_time.arrival)}), found with ${r.minimum_time.arrival_tests} arrival LPs in ${num(r.minimum_time.search_time_ms, 0, 'ms')}`],
                ["Paper's cost", `${sci(r.paper_cost, 6)}, against ${sci(r.minimum_time.l1_paper_cost, 6)} for the paper's plan, which settles ${r.minimum_time.l1_maneuver_orbits === null ? 'beyond the horizon' : `at orbit ${num(r.minimum_time.l1_maneuver_orbits, 0)}`}`],
              ]
            : []),
          ['Iterations', num(r.iterations, 0)],
          ['Solve time', num(r.solve_time_ms, 1, 'ms')],
          ['Max dynamics residual', r.max_dynamics_residual_rad !== undefined ? `${sci(r.max_dynamics_residual_rad, 2, 'rad')}, ${sci(r.max_dynamics_residual_m, 2, 'm')}` : '—'],
          ['Maneuver', r.maneuver_orbits === null ? 'not settled within the horizon' : `${num(r.maneuver_orbits, 0, 'orbits')} = ${num((r.maneuver_orbits * r.period_s) / 86400, 1, 'days')}`],
          ['Predicted completion', r.predicted_completion ? `${utc(r.predicted_completion)} (${relative(r.predicted_completion)})` : '—'],
        ]),
        facts([
          ['Starts', `${utc(p.epoch)}${p.input.requested_start ? ` (asked for: ${p.input.requested_start === 'next_command_window' ? 'the next command window' : p.input.requested_start})` : ''}`],
          ['Tracking', p.input.accepted_stale_tracking ? badge('stale tracking accepted', 'warn') : 'within the age limit'],
          ['Created', utc(p.created_at)],
          ['Reference orbit', `${num(inp.reference_altitude_km, 2, 'km')}, ${num(inp.reference_inclination_deg, 3, 'deg')}`],
          ['Model density', sci(inp.density_kg_m3, 3, 'kg/m³')],
          ['Orbital period', num(r.period_s, 1, 's')],
          ['Horizon', `${num(r.node_orbits.length - 1, 0, 'orbits')} (${duration((r.node_orbits.length - 1) * r.period_s)})`],
          ['Tracking records used', [inp.chief_tracking_record_id, ...inp.tracking_record_ids].map((x) => `#${x}`).join(', ')],
        ])
      )
    );
    // Every pair's closest predicted approach once apart; those under the formation's minimum
    // separation first.
    if (r.separations && r.separations.length) {
      const seps = [...r.separations].sort((x, y) => Number(y.below_minimum) - Number(x.below_minimum) || x.min_separation_km - y.min_separation_km);
      const flagged = seps.filter((x) => x.below_minimum).length;
      const kept = (r.kept_apart || []).map(([a, b]) => `${satName(a)} – ${satName(b)}`);
      detail.append(
        h('h3', {}, 'Closest approaches'),
        h(
          'p',
          { class: flagged ? 'hint-warn' : 'hint', id: 'plan-separation-summary' },
          flagged && inp.keep_apart
            ? `${flagged} pair${flagged === 1 ? '' : 's'} come closer than ${num(inp.min_separation_km ?? formation.min_separation_km, 3, 'km')} once apart: no plan from where the satellites were kept every pair apart, so this scheduled re-plan kept the bounds that fit. Change the targets or widen the Δa bounds before exporting commands.`
            : flagged
            ? `${flagged} pair${flagged === 1 ? '' : 's'} come closer than ${num(inp.min_separation_km ?? formation.min_separation_km, 3, 'km')} once apart: this plan was not held to it (the formation's "Closer pairs" is "flag only"). Change the targets, or have the planner hold pairs apart, before exporting commands.`
            : `No pair comes closer than ${num(inp.min_separation_km ?? formation.min_separation_km, 3, 'km')} once apart.`,
          kept.length ? ` Kept apart: ${kept.join(', ')} (held short of a place along the track they had no need to pass).` : '',
          carriedText(r, satName)
        ),
        table(
          [
            { label: 'Pair', cell: (x) => `${satName(x.satellite_id)} – ${satName(x.other_satellite_id)}` },
            { label: 'Closest [km]', num: true, cell: (x) => (x.below_minimum ? badge(num(x.min_separation_km, 3), 'bad') : num(x.min_separation_km, 3)) },
            { label: 'When', cell: (x) => `orbit ${num(x.at_orbits, 1)} (${utc(x.at, { seconds: false })})` },
            { label: 'Δa then [km]', num: true, cell: (x) => num(x.da_m / 1e3, 3) },
            { label: 'a|Δe| [km]', num: true, cell: (x) => num((x.eccentricity_m ?? 0) / 1e3, 3) },
            { label: 'Kind', cell: (x) => (x.crossing ? 'crossing (same place along the track)' : 'closest in-plane distance') },
          ],
          seps,
          { caption: 'Closest predicted approach of every pair: √((|Δa| − a|Δe|)² + (along-track chord − 2a|Δe|)²), each term at its least over the orbit (their eccentricity vectors differ by Δe), the cross-track term at its zero (twice an orbit)' }
        )
      );
    }
    // Where each satellite's mean altitude ends (its lowest over the plan: mean a only falls),
    // against the formation's floor, and how long it lives after.
    if (r.final_altitude_km && r.final_altitude_km.length) {
      const limited = new Set(r.floor_limited || []);
      const until = r.floor_until || null;
      const cut = r.horizon_cut || null;
      // Element.append writes null as the text "null": only the parts there are.
      const parts = [
        h('h3', {}, 'Altitude floor and lifetime'),
        h(
          'p',
          { class: limited.size ? 'hint-warn' : 'hint', id: 'plan-floor-summary' },
          until
            ? `${satName(until.satellite_id)} reaches the formation's floor of ${num(r.altitude_floor_km, 1, 'km')} on ${utc(until.floor_reached_at, { seconds: false })} even in LOW drag, within this plan: the floor is held to the maneuver's end instead, orbit ${until.until_orbits} (${utc(until.until, { seconds: false })}), where every satellite is above it (${until.altitude_km.map((a) => num(a, 1)).join(' / ')} km).`
            : `Every satellite is held above the formation's floor of ${num(r.altitude_floor_km, 1, 'km')} (its total drag within what takes it from its start down to the floor).`,
          limited.size ? ` The floor limits this plan: ${[...limited].map(satName).join(', ')} ${until ? 'reach it there' : 'end on it'}.` : ' The floor does not limit this plan.'
        ),
        cut
          ? h(
              'p',
              { class: 'hint-warn', id: 'plan-horizon-cut' },
              `Planned over ${cut.horizon_orbits} orbits, not the formation's ${cut.formation_horizon_orbits}: ${satName(cut.satellite_id)} leaves the atmosphere model (150 km) on ${utc(cut.floor_reached_at, { seconds: false })} even in LOW drag.`
            )
          : null,
        table(
          [
            { label: 'Satellite', cell: (i) => satName(r.satellite_ids[i]) },
            { label: 'Lowest mean altitude [km]', num: true, cell: (i) => (limited.has(r.satellite_ids[i]) ? badge(num(r.final_altitude_km[i], 2), 'warn') : num(r.final_altitude_km[i], 2)) },
            { label: 'Lifetime after the maneuver', num: true, cell: (i) => (r.lifetime_after_maneuver_months && r.lifetime_after_maneuver_months[i] !== null ? `${num(r.lifetime_after_maneuver_months[i], 1)} months` : '—') },
            { label: 'Lifetime after the plan', num: true, cell: (i) => (r.lifetime_months ? `${num(r.lifetime_months[i], 1)} months` : '—') },
            { label: 'Expected re-entry', cell: (i) => (r.reentry_at && r.reentry_at[i] ? utc(r.reentry_at[i], { seconds: false }) : '—') },
          ],
          r.satellite_ids.map((_, i) => i),
          {
            caption: r.reentry_at
              ? 'At the plan’s end; lifetime to re-entry (150 km) holding LOW drag, at the expected solar activity (the plan’s density carried by solar cycle 25’s expected course)'
              : 'At the plan’s end; lifetime to re-entry (150 km) holding LOW drag, in Vallado’s static atmosphere (a plan made before the solar cycle was counted)',
          }
        ),
      ];
      detail.append(...parts.filter(Boolean));
    }
    // u per satellite per orbit: a step per orbit, held to the next node.
    const t = nodeTimes(p);
    const box = h('div', { class: 'chart-box' });
    detail.append(h('h3', {}, 'Drag ratio u per satellite per orbit'), h('p', { class: 'hint' }, `u = 1: HIGH drag for the whole orbit; u = ${num(formation.u_min, 2)}: LOW drag throughout; between: HIGH for that fraction of the orbit.`), box);
    const series = r.u.map((row, i) => ({
      label: satName(r.satellite_ids[i]),
      y: [...row, row[row.length - 1]],
      stepped: true,
      width: 1.5,
    }));
    const x = t.slice(0, r.u[0].length + 1);
    chart(box, { title: 'u per orbit', x, yLabel: 'u (drag ratio)', unit: '1', digits: 3, series, height: 260, yRange: [0, 1.05] });
  };
  await showPlans();
  await showPlan();

  // Command plans.
  const cpSection = section('Command plans');
  root.append(cpSection);
  const cpList = h('div');
  const cpDetail = h('div');
  const cpStatus = h('div', { 'aria-live': 'polite' });
  const auditBox = h('div');
  const createButton = guard(h('button', { type: 'button', id: 'create-command-plan' }, 'Create a draft command plan'), 'creating a command plan', 'operator');
  const cpStale = staleTrackingGuard('command-plan-accept-stale');
  cpSection.append(
    h('p', { class: 'hint' }, 'A command plan turns a plan into timed HIGH/LOW drag commands for the next days: draft → approved (by an approver other than its author) → on board (exported for uplink) → replaced (when another is exported). A draft or approved plan whose plan or formation changed is outdated.'),
    h('div', { class: 'row' }, cpStale.element, createButton),
    cpStatus,
    cpList
  );
  root.append(cpDetail, section('Audit trail', auditBox));

  let commandPlans = null;
  const showCommandPlans = async () => {
    try {
      commandPlans = await api(`/api/v1/formations/${fid}/command-plans`);
    } catch (e) {
      replace(cpList, errorBox(e, 'The command plans could not be loaded'));
      return;
    }
    replace(
      cpList,
      table(
        [
          { label: 'Command plan', cell: (c) => h('a', { href: href('plan', { formation: fid, plan: state.plan, command_plan: c.id }) }, `#${c.id}`) },
          { label: 'State', cell: (c) => h('span', {}, stateBadge(c), c.outdated_because ? h('div', { class: 'hint-warn' }, c.outdated_because) : null) },
          { label: 'From plan', cell: (c) => (c.plan_id ? `#${c.plan_id}` : '—') },
          { label: 'Start (UTC)', cell: (c) => utc(c.start) },
          { label: 'End (UTC)', cell: (c) => utc(c.end) },
          { label: 'Created by', cell: (c) => c.created_by || '—' },
          { label: 'Approved by', cell: (c) => c.approved_by || '—' },
          { label: 'Exported', cell: (c) => (c.exported_at ? `${utc(c.exported_at)} by ${c.exported_by}` : '—') },
        ],
        commandPlans,
        { caption: 'Command plans of this formation', empty: 'No command plans yet.' }
      )
    );
  };
  const selectedCommandPlanId = () => {
    if (state.command_plan) return state.command_plan;
    return commandPlans && commandPlans.length ? commandPlans[0].id : undefined;
  };

  const showAudit = async () => {
    const cpid = selectedCommandPlanId();
    let rows;
    try {
      rows = await api('/api/v1/audit', { query: cpid ? { subject_kind: 'command_plan', subject_id: cpid, limit: 100 } : { limit: 50 } });
    } catch (e) {
      replace(auditBox, errorBox(e, 'The audit trail could not be loaded'));
      return;
    }
    replace(
      auditBox,
      h('p', { class: 'hint' }, cpid ? `Everything recorded about command plan #${cpid}.` : 'The latest recorded actions.'),
      table(
        [
          { label: 'When (UTC)', cell: (a) => utc(a.at) },
          { label: 'Who', cell: (a) => a.actor || '—' },
          { label: 'Action', cell: (a) => h('strong', {}, a.action) },
          { label: 'Subject', cell: (a) => `${a.subject_kind} #${a.subject_id}` },
          { label: 'Detail', cell: (a) => detailText(a.detail) },
        ],
        rows,
        { caption: 'Audit trail, newest first', empty: 'Nothing recorded yet.' }
      )
    );
  };

  const showCommandPlan = async () => {
    replace(cpDetail);
    const cpid = selectedCommandPlanId();
    if (!cpid || !commandPlans) return;
    let cp;
    try {
      cp = await api(`/api/v1/command-plans/${cpid}`);
    } catch (e) {
      cpDetail.append(errorBox(e, `Command plan #${cpid} could not be loaded`));
      return;
    }
    const sec = section(`Command plan #${cp.id}`);
    cpDetail.append(sec);
    const actionStatus = h('div', { 'aria-live': 'polite', id: 'command-plan-status' });
    const approve = h('button', { type: 'button', class: 'primary', id: 'approve-command-plan' }, 'Approve');
    const why = h('p', { class: 'hint', id: 'command-plan-why' });
    approve.addEventListener('click', () =>
      busy(approve, async () => {
        try {
          const who = requireRole('approving a command plan', 'approver');
          if (isSignedInAs(cp.created_by)) {
            throw new ApiError(0, { title: 'A second person must approve', detail: `Command plan #${cp.id} was created by ${cp.created_by}; someone else has to approve it (the two-person rule).` });
          }
          await api(`/api/v1/command-plans/${cp.id}/approve`, { method: 'POST' });
          await refresh(`Command plan #${cp.id} approved by ${who}.`);
        } catch (e) {
          replace(actionStatus, errorBox(e, 'Not approved'));
        }
      })
    );
    // The server exports an approved plan (POST) and re-sends the file of one exported (GET).
    const again = cp.state === 'on_board' || (cp.state === 'replaced' && !!cp.exported_at);
    const exportable = cp.state === 'approved' || again;
    const exportButtons = EXPORTS.map(([fmt, label, ext]) => {
      const b = h(
        'button',
        { type: 'button', disabled: !exportable, dataset: { format: fmt } },
        again ? `Download ${label} again` : `Export ${label}`
      );
      b.addEventListener('click', () =>
        busy(b, async () => {
          try {
            const who = again ? session()?.name : requireRole('exporting a command plan', 'approver');
            if (!again && isSignedInAs(cp.created_by)) {
              throw new ApiError(0, { title: 'A second person must export', detail: `Command plan #${cp.id} was created by ${cp.created_by}; someone else has to export it (the two-person rule).` });
            }
            const resp = await api(`/api/v1/command-plans/${cp.id}/export`, { method: again ? 'GET' : 'POST', query: { format: fmt }, raw: true });
            const blob = await resp.blob();
            const name = fileName(resp.headers.get('content-disposition')) || `command-plan-${cp.id}-${fmt}.${ext}`;
            download(blob, name);
            await refresh(`Command plan #${cp.id} exported as ${label} by ${who} (${name}, ${blob.size} bytes).`);
          } catch (e) {
            replace(actionStatus, errorBox(e, 'Not exported'));
          }
        })
      );
      return b;
    });
    sec.append(
      h(
        'div',
        { class: 'grid2' },
        facts([
          ['State', h('span', { id: 'command-plan-state', dataset: { state: cp.state } }, stateBadge(cp))],
          cp.outdated_because ? ['Outdated because', h('span', { id: 'command-plan-outdated', class: 'hint-warn' }, cp.outdated_because)] : null,
          ['From plan', cp.plan_id ? h('a', { href: href('plan', { formation: fid, plan: cp.plan_id, command_plan: cp.id }) }, `#${cp.plan_id}`) : '—'],
          ['Window', `${utc(cp.start)} → ${utc(cp.end)} (${duration(toSeconds(cp.end) - toSeconds(cp.start))})`],
          ['HIGH-drag placement', placementText(cp.placement)],
          ['Minimum dwell', num(cp.min_dwell_s, 0, 's')],
          ['Eclipse margin', num(cp.eclipse_margin_s, 0, 's')],
          ['Shadow and Sun models', [cp.shadow_model, cp.sun_model].filter(Boolean).join(', ') || '—'],
        ]),
        facts([
          ['Created', `${utc(cp.created_at)} by ${cp.created_by || '—'}`],
          ['Approved', cp.approved_at ? `${utc(cp.approved_at)} by ${cp.approved_by}` : 'not yet'],
          ['Exported', cp.exported_at ? `${utc(cp.exported_at)} by ${cp.exported_by}` : 'not yet'],
          cp.replaced_at ? ['Replaced', `${utc(cp.replaced_at)}${cp.replaced_by ? ` by command plan #${cp.replaced_by}` : ''}`] : null,
        ])
      ),
      h('div', { class: 'row actions', role: 'group', 'aria-label': 'Command plan actions' }, approve, ...exportButtons),
      why,
      actionStatus
    );
    // Approve only what the server would approve: a draft, by an approver other than its creator;
    // export likewise (an approved plan; downloading an exported one again is for everyone).
    const explain = () => {
      const who = session()?.name || '';
      const author = isSignedInAs(cp.created_by);
      const approveProblem = roleProblem('approving a command plan', 'approver');
      const reasons = [];
      if (cp.state !== 'draft') {
        reasons.push(
          cp.state === 'outdated'
            ? `Command plan #${cp.id} is outdated (${cp.outdated_because || 'its plan or formation changed'}): it can be neither approved nor exported; plan again and make a new one.`
            : `Command plan #${cp.id} is ${STATES[cp.state]?.[0] || cp.state}: only a draft can be approved.`
        );
      } else if (author) {
        reasons.push(`A second person must approve: ${cp.created_by} created command plan #${cp.id}; someone else has to approve and export it (the two-person rule).`);
      } else if (approveProblem) {
        reasons.push(approveProblem);
      }
      if (cp.state === 'draft') reasons.push('Export needs an approved plan.');
      else if (cp.state === 'approved' && author) reasons.push(`${cp.created_by} created it: someone else has to export it.`);
      else if (cp.state === 'approved' && approveProblem) reasons.push(roleProblem('exporting a command plan', 'approver'));
      approve.disabled = cp.state !== 'draft' || author || !!approveProblem;
      approve.title = approve.disabled && cp.state === 'draft' ? (author ? 'The two-person rule: the author cannot approve' : approveProblem || '') : '';
      for (const b of exportButtons) {
        const blocked = !exportable || (!again && (author || !!approveProblem));
        b.disabled = blocked;
        b.title = exportable && !again && blocked ? (author ? 'The two-person rule: the author cannot export' : roleProblem('exporting a command plan', 'approver')) : '';
      }
      why.textContent = reasons.length ? reasons.join(' ') : `Signed in as ${who} (${session()?.role}).`;
    };
    explain();
    const onOperator = () => {
      if (!approve.isConnected) {
        window.removeEventListener('dragfleet:operator', onOperator);
        return;
      }
      explain();
    };
    window.addEventListener('dragfleet:operator', onOperator);
    // The weekly timeline: one chart per satellite, zoomed together.
    sec.append(h('h3', {}, 'Command timeline (shaded: eclipse)'));
    const end = toSeconds(cp.end);
    const start = toSeconds(cp.start);
    for (const s of cp.satellites) {
      const box = h('div', { class: 'chart-box timeline' });
      sec.append(box);
      const cmds = [...s.commands].sort((a, b) => toSeconds(a.time) - toSeconds(b.time));
      const x = [start, ...cmds.map((c) => toSeconds(c.time)), end];
      const first = cmds.length ? cmds[0].command : 'LOW_DRAG';
      const y = [first === 'HIGH_DRAG' && toSeconds(cmds[0].time) <= start ? 1 : 0, ...cmds.map((c) => (c.command === 'HIGH_DRAG' ? 1 : 0))];
      y.push(y[y.length - 1]);
      const j = joinSeries([{ x, y }]);
      chart(box, {
        title: `${s.name || satName(s.satellite_id)}${s.norad_id ? ` (NORAD ${s.norad_id})` : ''}: ${plural(s.commands_count ?? s.commands.length, 'command')}, HIGH drag ${num((s.high_drag_s || 0) / 3600, 1, 'h')}`,
        x: j.x,
        yLabel: 'Attitude',
        unit: '',
        height: 150,
        group: `command-plan-${cp.id}`,
        yRange: [-0.15, 1.15],
        yTicks: [[0, 'LOW'], [1, 'HIGH']],
        bands: (s.eclipses || []).map((e) => [toSeconds(e.start), toSeconds(e.end)]),
        series: [
          {
            label: 'Commanded mode',
            y: j.ys[0],
            stepped: true,
            color: '#c2271f',
            width: 1.5,
            valueText: (v) => (v >= 0.5 ? 'HIGH drag' : 'LOW drag'),
            uplot: { fill: 'rgba(194, 39, 31, 0.22)', fillTo: 0 },
          },
        ],
      });
    }
    sec.append(
      table(
        [
          { label: 'Satellite', cell: (s) => s.name || satName(s.satellite_id) },
          { label: 'Commands', num: true, cell: (s) => num(s.commands_count ?? s.commands.length, 0) },
          { label: 'HIGH drag commanded', num: true, cell: (s) => num((s.high_drag_s || 0) / 3600, 2, 'h') },
          { label: 'HIGH drag planned', num: true, cell: (s) => (s.planned_high_drag_s === undefined ? '—' : num(s.planned_high_drag_s / 3600, 2, 'h')) },
          { label: 'Owed at the end', num: true, cell: (s) => (s.owed_high_drag_s === undefined ? '—' : num(s.owed_high_drag_s / 60, 1, 'min')) },
          { label: 'Adjusted passes', num: true, cell: (s) => (s.adjusted_passes === undefined ? '—' : num(s.adjusted_passes, 0)) },
          { label: 'Max drag error, other passes', num: true, cell: (s) => (s.max_pass_drag_error === undefined ? '—' : num(100 * s.max_pass_drag_error, 2, '%')) },
          { label: 'Eclipses', num: true, cell: (s) => num((s.eclipses || []).length, 0) },
          { label: 'First command (UTC)', cell: (s) => (s.commands[0] ? `${utc(s.commands[0].time)} ${mode(s.commands[0].command)}` : '—') },
        ],
        cp.satellites,
        { caption: 'Commands per satellite' }
      ),
      ...cp.satellites.map((s) =>
        h(
          'details',
          { class: 'data-table' },
          h('summary', {}, `Passes of ${s.name || satName(s.satellite_id)}: planned against commanded u (${(s.passes || []).length} orbits)`),
          table(
            [
              { label: 'Orbit', num: true, cell: (p) => String(p.orbit) },
              { label: 'Start (UTC)', cell: (p) => utc(p.start) },
              { label: 'End (UTC)', cell: (p) => utc(p.end) },
              { label: 'Planned u', num: true, cell: (p) => num(p.planned_u, 3) },
              { label: 'Commanded u', num: true, cell: (p) => num(p.commanded_u, 3) },
              { label: 'Adjusted', cell: (p) => (p.adjusted ? badge('adjusted', 'warn', 'dwell or eclipse limits changed this pass') : '') },
            ],
            s.passes || []
          )
        )
      )
    );
  };

  const refresh = async (message) => {
    await showCommandPlans();
    await showCommandPlan();
    await showAudit();
    if (message) {
      const st = document.getElementById('command-plan-status');
      if (st) flash(st, message);
    }
  };

  createButton.addEventListener('click', () =>
    busy(createButton, async () => {
      try {
        requireRole('creating a command plan', 'operator');
        const p = selectedPlan();
        const body = { accept_stale_tracking: cpStale.accepted() };
        if (p) body.plan_id = p.id;
        const cp = await api(`/api/v1/formations/${fid}/command-plans`, { method: 'POST', json: body });
        state.command_plan = cp.id;
        remember();
        await refresh();
        flash(cpStatus, `Draft command plan #${cp.id} created by ${cp.created_by}.`);
      } catch (e) {
        cpStale.show(cpStatus, e, 'No command plan was created');
      }
    })
  );

  await showCommandPlans();
  await showCommandPlan();
  await showAudit();
  remember();
}

function placementText(p) {
  if (!p) return '—';
  const mode = typeof p === 'string' ? p : p.mode;
  if (mode === 'eclipse_only') return 'in eclipse only';
  if (mode === 'argument_of_latitude') {
    const c = typeof p === 'object' ? p.center_deg : undefined;
    return c === undefined ? 'around an argument of latitude' : `centred on argument of latitude ${num(c, 1, 'deg')}`;
  }
  return String(mode);
}

function detailText(d) {
  if (d === null || d === undefined) return '';
  if (typeof d === 'string') return d;
  // An absent part (a plan made by hand has no job_id) is left out rather than shown as null.
  return Object.entries(d)
    .filter(([, v]) => v !== null && v !== undefined)
    .map(([k, v]) => `${k}: ${typeof v === 'object' ? JSON.stringify(v) : v}`)
    .join('; ');
}

function fileName(disposition) {
  if (!disposition) return null;
  const m = /filename\*?=(?:UTF-8'')?"?([^";]+)"?/i.exec(disposition);
  return m ? decodeURIComponent(m[1]) : null;
}

function download(blob, name) {
  const url = URL.createObjectURL(blob);
  const a = h('a', { href: url, download: name, class: 'visually-hidden' }, name);
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

/**
 * What a plan says of the separation bounds it carried from the formation's previous plan: how
 * many it kept, and each it dropped with why ('' when it carried none).
 */
function carriedText(r, satName) {
  const carried = (r.separation_bounds || []).filter((b) => b.carried_from_plan_id != null);
  const dropped = r.separation_bounds_dropped || [];
  const from = (carried[0] || dropped[0])?.carried_from_plan_id;
  if (from == null) return '';
  const parts = [` ${carried.length} bound${carried.length === 1 ? '' : 's'} carried from plan #${from} (a pair held back stays held back).`];
  if (dropped.length) {
    parts.push(` Not carried: ${dropped.map((b) => `${satName(b.satellite_id)} – ${satName(b.other_satellite_id)} (${b.dropped_because})`).join('; ')}.`);
  }
  return parts.join('');
}
