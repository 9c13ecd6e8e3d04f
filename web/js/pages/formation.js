// Formation: measured relative Δθ, ΔΩ and Δa against the latest plan's prediction, the targets,
// spherical distances, the predicted completion date, the drift flag, and the achievable set
// ΔΩ = k4 (Δθ_f + 2πℓ) with the targets on it.

import { api } from '../api.js';
import { PALETTE, chart, joinSeries } from '../charts.js';
import { badge, errorBox, facts, h, section, table } from '../dom.js';
import { formationForm } from '../editors.js';
import { duration, num, relative, signed, toSeconds, utc } from '../format.js';
import { formationPicker, nodeTimes } from '../formations.js';
import { achievableLines, wrapDeg } from '../physics.js';
import { href, setParams } from '../routes.js';
import { STALE_TEXT, isStale } from '../thresholds.js';

export async function render(root, params) {
  const picked = await formationPicker(root, params, 'formation');
  const [sats, fleet] = await Promise.all([api('/api/v1/satellites').catch(() => []), api('/api/v1/fleet').catch(() => [])]);
  if (picked && !picked.formation) return;
  if (!picked) {
    if (sats.length >= 2) {
      root.append(section('New formation', formationForm({ satellites: sats, fleet, onSaved: (f) => { location.hash = href('formation', { id: f.id }); } })));
    }
    return;
  }
  const id = picked.formation.id;
  setParams({ id });
  const [formation, stateR, plans, history] = await Promise.all([
    api(`/api/v1/formations/${id}`),
    api(`/api/v1/formations/${id}/state`).then((v) => ({ v }), (e) => ({ e })),
    // The list holds summaries: the latest plan's body is read by its id.
    api(`/api/v1/formations/${id}/plans`, { query: { limit: 1 } })
      .then((list) => (list.length ? api(`/api/v1/plans/${list[0].id}`).then((p) => [p]) : []))
      .catch((e) => ({ error: e })),
    api(`/api/v1/formations/${id}/history`).catch((e) => ({ error: e })),
  ]);
  const name = new Map(sats.map((s) => [s.id, s.name]));
  const satName = (sid) => name.get(sid) || `satellite #${sid}`;
  const plan = Array.isArray(plans) && plans.length ? plans[0] : null;
  const state = stateR.v || null;

  // Summary and drift flag.
  const summary = section('Status');
  root.append(summary);
  summary.append(driftFlag(formation, satName, state, plan));
  if (stateR.e) summary.append(errorBox(stateR.e, 'The relative state could not be computed'));
  const completion = plan && plan.result.predicted_completion;
  summary.append(
    h(
      'div',
      { class: 'grid2' },
      facts([
        ['Chief', satName(formation.chief_id)],
        ['Members', formation.members.map((m) => satName(m.satellite_id)).join(', ')],
        ['State epoch', state ? utc(state.epoch) : '—'],
        [
          'Oldest tracking used',
          state
            ? h('span', {}, duration(state.oldest_tracking_age_s), ' old ', isStale(state.oldest_tracking_age_s) ? badge('stale', 'warn', `older than ${STALE_TEXT}`) : badge('fresh', 'ok'))
            : '—',
        ],
        ['Chief mean altitude', state ? num(state.chief_altitude_km, 2, 'km') : '—'],
        ['k4 (ΔΩ per Δθ)', formation.k4 !== undefined ? num(formation.k4, 6) : 'needs the chief’s tracking'],
      ]),
      facts([
        [
          'Predicted completion',
          completion
            ? h('strong', { id: 'predicted-completion' }, `${utc(completion)} (${relative(completion)})`)
            : plan
              ? 'not within the plan’s horizon'
              : 'no plan yet',
        ],
        ['Maneuver', plan && plan.result.maneuver_orbits !== null ? `${num(plan.result.maneuver_orbits, 0, 'orbits')} = ${num((plan.result.maneuver_orbits * plan.result.period_s) / 86400, 1, 'days')}` : '—'],
        ['Latest plan', plan ? h('a', { href: href('plan', { formation: id, plan: plan.id }) }, `#${plan.id}, ${utc(plan.created_at)} (${plan.result.status})`) : 'none: run the planner on the Plan page'],
        ['Δa bounds', `${num(formation.da_min_km, 1, 'km')} … ${num(formation.da_max_km, 1, 'km')}`],
        ['Horizon', num(formation.horizon_orbits, 0, 'orbits')],
        ['Re-plan', `every ${num(formation.replan_every_hours, 0, 'h')} at ${formation.replan_at_utc} UTC${formation.schedule && formation.schedule.next_replan ? `; next ${utc(formation.schedule.next_replan)}` : ''}`],
        formation.placement
          ? ['HIGH-drag placement', formation.placement === 'eclipse_only' ? 'in eclipse only' : `around argument of latitude ${num(formation.placement_center_deg, 1, 'deg')}`]
          : null,
      ])
    )
  );
  if (plans && plans.error) summary.append(errorBox(plans.error, 'The plans could not be loaded'));

  // Edit: a change outdates the command plans made before it (the server marks them).
  const edit = h('details', { class: 'card', id: 'edit-formation' }, h('summary', {}, h('h2', { class: 'inline' }, `Edit ${formation.name}`)));
  edit.append(
    h('p', { class: 'hint' }, 'Saving a change marks the draft and approved command plans made before it outdated: plan again, then make a new command plan.'),
    formationForm({
      formation,
      satellites: sats,
      fleet,
      onSaved: () => window.dispatchEvent(new HashChangeEvent('hashchange')),
    })
  );
  root.append(edit);

  // Members now.
  const members = section('Members now');
  root.append(members);
  const byMember = new Map((state ? state.members : []).map((m) => [m.satellite_id, m]));
  members.append(
    table(
      [
        { label: 'Member', cell: (m) => satName(m.satellite_id) },
        { label: 'Target Δθ* = Δθ_f + 360°ℓ', num: true, cell: (m) => `${num(m.target_dtheta_deg, 3, 'deg')} (ℓ = ${m.l})` },
        { label: 'Target ΔΩ*', num: true, cell: (m) => num(m.target_draan_deg, 4, 'deg') },
        { label: 'Δθ now', num: true, cell: (m) => num(byMember.get(m.satellite_id)?.dtheta_deg, 3, 'deg') },
        { label: 'Δθ to go', num: true, cell: (m) => { const s = byMember.get(m.satellite_id); return s ? signed(m.target_dtheta_deg - s.dtheta_deg, 3, 'deg') : '—'; } },
        { label: 'ΔΩ now', num: true, cell: (m) => num(byMember.get(m.satellite_id)?.draan_deg, 4, 'deg') },
        { label: 'Δa now', num: true, cell: (m) => num(byMember.get(m.satellite_id)?.da_m, 1, 'm') },
        { label: 'Spherical distance', num: true, cell: (m) => num(byMember.get(m.satellite_id)?.spherical_distance_km, 1, 'km') },
        { label: 'Tracking epoch (UTC)', cell: (m) => utc(byMember.get(m.satellite_id)?.tracking_epoch) },
      ],
      formation.members,
      { caption: 'Relative state of each member with respect to the chief' }
    )
  );

  // Histories against the plan.
  const plots = section('Relative state: measured against the latest plan');
  root.append(plots);
  if (history.error) plots.append(errorBox(history.error, 'The measured history could not be loaded'));
  const measured = new Map((history.members || []).map((m) => [m.satellite_id, m.points]));
  plots.append(
    h('p', { class: 'hint' }, 'Points: measured (tracking). Dashed: the latest plan’s prediction from its epoch. Dotted: the target. Red lines on the Δθ chart: where the plan has a pair pass the same place along the track (Δθ + ΔΩ cos i between them through a whole revolution, on the plan’s own trajectory), when only Δa and the cross-track offset keep them apart; the plan page lists each pair’s closest approach. The four charts zoom together.')
  );
  const times = plan ? nodeTimes(plan) : [];
  const rowOf = (sid) => (plan ? plan.result.satellite_ids.indexOf(sid) - 1 : -1);
  const grid = h('div', { class: 'grid2' });
  plots.append(grid);
  // One time range for the four charts: the measurements and the plan's nodes.
  const allTimes = [...[...measured.values()].flat().map((p) => toSeconds(p.epoch)), ...(times.length ? [times[0], times[times.length - 1]] : [])].filter(Number.isFinite);
  const xRange = allTimes.length ? [Math.min(...allTimes), Math.max(...allTimes)] : undefined;
  const crossings = plan && times.length ? predictedCrossings(plan, formation, times, rowOf, satName) : [];
  const quantities = [
    { key: 'dtheta_deg', title: 'Δθ (along-track)', axis: 'Δθ', unit: 'deg', digits: 3, predicted: (r) => plan.result.dtheta_deg[r], target: (m) => m.target_dtheta_deg },
    {
      key: 'draan_deg',
      title: 'ΔΩ (cross-track)',
      axis: 'ΔΩ',
      unit: 'deg',
      digits: 4,
      predicted: (r, m) => {
        if (plan.result.draan_deg) return plan.result.draan_deg[r];
        // The linear model: ΔΩ moves with Δθ by k4 (ΔΩ_k = ΔΩ_0 + k4 (Δθ_k − Δθ_0)).
        const init = (plan.input.initial || []).find((x) => x.satellite_id === m.satellite_id);
        const k4 = formation.k4;
        if (!init || k4 === undefined) return null;
        const d = plan.result.dtheta_deg[r];
        return d.map((v) => init.draan_deg + k4 * (v - d[0]));
      },
      target: (m) => m.target_draan_deg,
    },
    { key: 'da_m', title: 'Δa (semi-major axis)', axis: 'Δa', unit: 'm', digits: 1, predicted: (r) => plan.result.da_m[r], target: () => 0 },
    { key: 'distance_km', title: 'Spherical distance', axis: 'Spherical distance', unit: 'km', digits: 1, predicted: null, target: null },
  ];
  for (const q of quantities) {
    const parts = [];
    const series = [];
    formation.members.forEach((m, i) => {
      const color = PALETTE[i % PALETTE.length];
      const pts = measured.get(m.satellite_id) || [];
      parts.push({ x: pts.map((p) => toSeconds(p.epoch)), y: pts.map((p) => p[q.key]) });
      series.push({ label: `${satName(m.satellite_id)} measured`, color, points: true, width: 1 });
      const r = rowOf(m.satellite_id);
      if (plan && q.predicted && r >= 0) {
        const y = q.predicted(r, m);
        if (y) {
          parts.push({ x: times, y });
          series.push({ label: `${satName(m.satellite_id)} plan #${plan.id}`, color, dash: [8, 5], width: 1.5 });
        }
      }
      if (q.target) {
        const t = q.target(m);
        if (t !== undefined && t !== null) {
          if (xRange) {
            parts.push({ x: xRange, y: [t, t] });
            series.push({ label: `${satName(m.satellite_id)} target`, color, dash: [2, 5], width: 1.5 });
          }
        }
      }
    });
    const box = h('div', { class: 'chart-box' });
    grid.append(box);
    const j = joinSeries(parts);
    if (!j.x.length) {
      box.append(h('p', { class: 'empty' }, `${q.title}: no data yet.`));
      continue;
    }
    chart(box, {
      title: `${q.title} [${q.unit}]`,
      x: j.x,
      yLabel: q.axis,
      unit: q.unit,
      digits: q.digits,
      group: `formation-${id}`,
      height: 250,
      xRange,
      // Unlabelled on the plot (crossings of several pairs fall close together); listed below.
      markers: q.key === 'dtheta_deg' ? crossings.map(({ x, color }) => ({ x, color })) : [],
      series: series.map((s, i) => ({ ...s, y: j.ys[i] })),
    });
    if (q.key === 'dtheta_deg' && crossings.length) {
      box.append(
        h(
          'p',
          { class: 'hint', id: 'formation-crossings' },
          `Planned crossings (red): ${crossings.map((c) => `${c.label} ${utc(c.x, { seconds: false })}`).join('; ')}.`
        )
      );
    }
  }

  // The achievable set.
  const ach = section('Achievable set: ΔΩ_f = k4 (Δθ_f + 2πℓ)');
  root.append(ach);
  if (formation.k4 === undefined) {
    ach.append(h('p', { class: 'empty' }, 'k4 needs the chief’s tracking: upload tracking first.'));
  } else {
    const ls = formation.members.map((m) => m.l);
    const lo = Math.min(0, ...ls) - 1;
    const hi = Math.max(0, ...ls) + 1;
    const range = [];
    for (let k = lo; k <= hi; k++) range.push(k);
    const lines = achievableLines(formation.k4, range);
    const parts = lines.map((ln) => ({ x: ln.x, y: ln.y }));
    const series = lines.map((ln) => ({ label: `ℓ = ${ln.l}`, y: null, color: '#8a94a6', width: ls.includes(ln.l) ? 2 : 1, dash: ls.includes(ln.l) ? undefined : [4, 4] }));
    formation.members.forEach((m, i) => {
      const color = PALETTE[i % PALETTE.length];
      parts.push({ x: [wrapDeg(m.dtheta_f_deg) + 1e-9 * (i + 1)], y: [formation.k4 * m.target_dtheta_deg] });
      series.push({ label: `${satName(m.satellite_id)} target (ℓ = ${m.l})`, color, line: false, points: true, pointSize: 12 });
      const s = byMember.get(m.satellite_id);
      if (s) {
        parts.push({ x: [s.dtheta_wrapped_deg + 2e-9 * (i + 1)], y: [s.draan_deg] });
        series.push({ label: `${satName(m.satellite_id)} now`, color, line: false, points: true, pointSize: 7 });
      }
    });
    const j = joinSeries(parts);
    const box = h('div', { class: 'chart-box' });
    ach.append(
      h('p', { class: 'hint' }, `Every reachable final state lies on one of these lines (k4 = ${num(formation.k4, 6)} at the chief’s latest orbit): ΔΩ changes by ${num(formation.k4 * 360, 4, 'deg')} per relative revolution. Large points: targets; small points: the members now.`),
      box
    );
    chart(box, {
      title: 'ΔΩ_f against Δθ_f [deg]',
      xTime: false,
      x: j.x,
      xLabel: 'Δθ_f (wrapped) [deg]',
      xUnit: 'deg',
      yLabel: 'ΔΩ_f',
      unit: 'deg',
      digits: 4,
      height: 300,
      series: series.map((s, i) => ({ ...s, y: j.ys[i] })),
    });
  }
}

function driftFlag(formation, satName, state, plan) {
  const limits = ` (limits: Δθ ${num(formation.drift_dtheta_deg, 3, 'deg')}, Δa ${num(formation.drift_da_m, 0, 'm')} from the plan)`;
  if (formation.drift) {
    const d = formation.drift;
    return h(
      'div',
      { class: 'flag flag-bad', role: 'alert', id: 'drift-flag' },
      badge('DRIFT', 'bad'),
      ` Detected ${utc(d.detected_at)}: ${satName(d.satellite_id)}${d.tracking_epoch ? ` (tracking of ${utc(d.tracking_epoch)})` : ''} departed from plan #${d.plan_id}${d.command_plan_id ? ` (flown by command plan #${d.command_plan_id})` : ''} by ${signed(d.dtheta_departure_deg, 3, 'deg')} in Δθ and ${signed(d.da_departure_m, 0, 'm')} in Δa${limits}. `,
      d.conjunction
        ? h(
            'strong',
            { id: 'drift-conjunction' },
            `Flying the commands on board from here, ${satName(d.conjunction.satellite_id)} and ${satName(d.conjunction.other_satellite_id)} pass ${num(d.conjunction.predicted_km, 3, 'km')} apart at ${utc(d.conjunction.at)} (Δa ${signed(d.conjunction.da_m, 0, 'm')}), under the formation's ${num(d.conjunction.min_separation_km, 1, 'km')}; the plan they fly kept them ${num(d.conjunction.planned_km, 1, 'km')} apart. `
          )
        : null,
      d.command_plan_id
        ? d.replan_job_id
          ? h('a', { href: href('jobs', { formation_id: formation.id }) }, `Corrective command plan job #${d.replan_job_id} queued; the flag clears when new commands are exported.`)
          : 'A corrective command plan awaits approval and uplink; the flag clears when new commands are exported.'
        : d.replan_job_id
          ? h('a', { href: href('jobs', { formation_id: formation.id }) }, `Re-plan job #${d.replan_job_id} queued.`)
          : 'A re-plan is due.'
    );
  }
  // No drift flag only means something when the tracking it was checked with is recent: with
  // stale (or no) tracking, whether the formation follows its plan is unknown — never green.
  if (!state || isStale(state.oldest_tracking_age_s)) {
    return h(
      'div',
      { class: 'flag flag-warn', role: 'alert', id: 'drift-flag' },
      badge('drift unknown: tracking stale', 'warn'),
      state
        ? ` The oldest tracking of this formation is ${duration(state.oldest_tracking_age_s)} old, older than ${STALE_TEXT}: the drift watch has nothing recent to hold against the plan. Upload new tracking; plans from this tracking need “accept stale tracking”.`
        : ' The formation has no usable tracking, so the drift watch cannot compare it with a plan.'
    );
  }
  if (!plan) {
    return h('p', { class: 'flag', id: 'drift-flag' }, badge('no plan yet', 'neutral'), ' The drift watch compares new tracking with the plan flown (that of the commands on board, else the latest): run the planner on the Plan page.');
  }
  return h('p', { class: 'flag flag-ok', id: 'drift-flag' }, badge('no drift', 'ok'), ` Measured states follow the plan flown${limits}.`);
}

// Where the plan has two satellites pass the same place along the track, as the planner counts
// it (`result.separations`): on the LP's own trajectory (`lp_dtheta_deg` and `lp_draan_deg`; a
// plan stored before the latter has ΔΩ moving with Δθ by the formation's k4 from the plan's
// start), ψ = Δθ + ΔΩ cos i between them (a member's own
// against the chief, or the difference of two members') through a multiple of 360°, linearly
// between the plan's nodes. Δθ alone is not it: the satellite ahead in node is ΔΩ cos i behind in
// its own argument of latitude when the two are abreast, so a member that ends a whole lap ahead
// of the chief (Δθ* = 360°, ΔΩ* = 360° k4) stops short of the chief's place and never passes it.
// Not the dashed prediction's: flown open loop over a long horizon, that drifts from the LP as
// the satellites descend into denser air (the nightly re-plan corrects it). Starting exactly on
// one (deployed together) is not a crossing.
function predictedCrossings(plan, formation, times, rowOf, satName) {
  const cosI = Math.cos(((plan.input.reference_inclination_deg ?? NaN) * Math.PI) / 180);
  if (!Number.isFinite(cosI)) return [];
  const psiOf = (m) => {
    const r = rowOf(m.satellite_id);
    if (r < 0) return null;
    const init = (plan.input.initial || []).find((x) => x.satellite_id === m.satellite_id);
    const lp = plan.result.lp_dtheta_deg ? plan.result.lp_dtheta_deg[r] : null;
    const lpRaan = plan.result.lp_draan_deg ? plan.result.lp_draan_deg[r] : null;
    if (lp && lpRaan && lpRaan.length === lp.length) return lp.map((v, k) => v + lpRaan[k] * cosI);
    if (lp && init && formation.k4 !== undefined) return lp.map((v) => v + (init.draan_deg + formation.k4 * (v - lp[0])) * cosI);
    // Without the LP's own (older plans) or k4: the prediction's.
    const dtheta = plan.result.dtheta_deg[r];
    const draan = plan.result.draan_deg ? plan.result.draan_deg[r] : null;
    if (!dtheta || !draan || draan.length !== dtheta.length) return null;
    return dtheta.map((v, k) => v + draan[k] * cosI);
  };
  const rows = formation.members.map((m) => ({ id: m.satellite_id, y: psiOf(m) })).filter((r) => r.y && r.y.length === times.length);
  const pairs = rows.map((r) => ({ a: formation.chief_id, b: r.id, d: r.y }));
  for (let i = 0; i < rows.length; i += 1) {
    for (let j = i + 1; j < rows.length; j += 1) {
      pairs.push({ a: rows[i].id, b: rows[j].id, d: rows[i].y.map((v, k) => v - rows[j].y[k]) });
    }
  }
  const out = [];
  for (const { a, b, d } of pairs) {
    for (let k = 1; k < d.length; k += 1) {
      const [d0, d1] = [d[k - 1], d[k]];
      const lo = Math.ceil(Math.min(d0, d1) / 360);
      const hi = Math.floor(Math.max(d0, d1) / 360);
      for (let n = lo; n <= hi; n += 1) {
        const c = 360 * n;
        if ((d0 - c) * (d1 - c) >= 0 && !(d1 === c && d0 !== c)) continue;
        const t = times[k - 1] + ((c - d0) / (d1 - d0)) * (times[k] - times[k - 1]);
        out.push({ x: t, color: '#b00020', label: `${satName(a)} × ${satName(b)}`, a, b });
      }
    }
  }
  return out.sort((p, q) => p.x - q.x);
}
