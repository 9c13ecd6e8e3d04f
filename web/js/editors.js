// The forms that create and edit satellites and formations (Fleet and Formation pages). Hints are
// computed as the operator types (area/mass, the drag ratio LOW_DRAG flies, each target's ΔΩ_f and
// analytic minimum time from /api/v1/feasibility); the server decides, and its problem's `field`
// is shown next to that input.

import { api } from './api.js';
import { busy, clearFieldErrors, errorBox, field, fieldError, flash, h, replace } from './dom.js';
import { duration, num, utc } from './format.js';
import { guard, hasRole, requireRole } from './session.js';

/** What the server accepts (openapi.yaml: SatelliteInput), for the hints. */
export const SATELLITE_LIMITS = {
  mass_kg: [0.1, 1e6],
  drag_coefficient: [1, 4],
  area_per_mass_m2_per_kg: [1e-4, 0.3],
};

/** The model's altitude range [km] (exponential atmosphere), for the formation's hints. */
export const ALTITUDE_RANGE_KM = [150, 1000];

const WEEKDAYS = ['monday', 'tuesday', 'wednesday', 'thursday', 'friday', 'saturday', 'sunday'];

function numberInput(id, value, attrs = {}) {
  return h('input', { id, name: id, type: 'number', step: 'any', inputmode: 'decimal', value: value === undefined || value === null ? '' : String(value), ...attrs });
}

/** The number in an input, or undefined when it is empty (the server's default then applies). */
function numberOf(el) {
  const t = el.value.trim();
  return t === '' ? undefined : Number(t);
}

function textOf(el) {
  const t = el.value.trim();
  return t === '' ? undefined : t;
}

/** A live hint below a control: text and a kind (ok, warn). */
function hintSetter(el) {
  return (text, kind = '') => {
    el.textContent = text;
    el.className = `hint${kind ? ` hint-${kind}` : ''}`;
  };
}

/**
 * The satellite form: create (no `satellite`) or edit one. `onSaved(satellite)` after the server
 * stored it.
 */
export function satelliteForm({ satellite = null, onSaved } = {}) {
  const p = satellite ? `sat-${satellite.id}` : 'sat-new';
  const c = {
    name: h('input', { id: `${p}-name`, name: 'name', maxlength: 64, value: satellite?.name || '', autocomplete: 'off', spellcheck: 'false' }),
    norad_id: h('input', { id: `${p}-norad`, name: 'norad_id', value: satellite?.norad_id ?? '', inputmode: 'numeric', autocomplete: 'off', placeholder: 'e.g. 25544 or A0000' }),
    cospar_id: h('input', { id: `${p}-cospar`, name: 'cospar_id', value: satellite?.cospar_id ?? '', autocomplete: 'off', placeholder: 'e.g. 1998-067A' }),
    mass_kg: numberInput(`${p}-mass`, satellite?.mass_kg, { min: 0.1, max: 1e6 }),
    drag_coefficient: numberInput(`${p}-cd`, satellite?.drag_coefficient ?? (satellite ? '' : 2.2), { min: 1, max: 4 }),
    area_high_m2: numberInput(`${p}-area-high`, satellite?.area_high_m2, { min: 0 }),
    area_low_m2: numberInput(`${p}-area-low`, satellite?.area_low_m2, { min: 0 }),
  };
  const hints = {
    mass_kg: h('span', { class: 'hint', id: `${p}-mass-live` }),
    drag_coefficient: h('span', { class: 'hint', id: `${p}-cd-live` }),
    area_high_m2: h('span', { class: 'hint', id: `${p}-area-high-live` }),
    area_low_m2: h('span', { class: 'hint', id: `${p}-area-low-live` }),
  };
  const submit = h('button', { type: 'submit', class: 'primary' }, satellite ? `Save ${satellite.name}` : 'Create satellite');
  guard(submit, satellite ? 'changing a satellite' : 'creating a satellite', 'operator');
  const status = h('div', { 'aria-live': 'polite', class: 'form-status' });
  const withHint = (label, el, live, hint) => {
    const f = field(label, el, hint);
    f.append(live);
    return f;
  };
  const update = () => {
    const m = numberOf(c.mass_kg);
    const cd = numberOf(c.drag_coefficient);
    const hi = numberOf(c.area_high_m2);
    const lo = numberOf(c.area_low_m2);
    const [mMin, mMax] = SATELLITE_LIMITS.mass_kg;
    hintSetter(hints.mass_kg)(m === undefined ? '' : m >= mMin && m <= mMax ? '' : `outside ${mMin}–${mMax.toExponential(0)} kg: the server will refuse it`, m === undefined || (m >= mMin && m <= mMax) ? '' : 'warn');
    const [cMin, cMax] = SATELLITE_LIMITS.drag_coefficient;
    hintSetter(hints.drag_coefficient)(cd === undefined || (cd >= cMin && cd <= cMax) ? '' : `outside ${cMin}–${cMax}: the server will refuse it`, cd === undefined || (cd >= cMin && cd <= cMax) ? '' : 'warn');
    if (hi !== undefined && m) {
      const [rMin, rMax] = SATELLITE_LIMITS.area_per_mass_m2_per_kg;
      const r = hi / m;
      const ok = r >= rMin && r <= rMax;
      hintSetter(hints.area_high_m2)(
        `area/mass = ${num(r, r < 0.01 ? 5 : 3, 'm²/kg')}${ok ? '' : ` — outside ${rMin}–${rMax} m²/kg (a units slip?): the server will refuse it`}`,
        ok ? '' : 'warn'
      );
    } else hintSetter(hints.area_high_m2)('');
    if (hi && lo !== undefined) {
      const ratio = lo / hi;
      const ok = lo > 0 && lo < hi;
      hintSetter(hints.area_low_m2)(
        ok ? `LOW_DRAG flies u = area_low/area_high = ${num(ratio, 3)}: a formation's u_min must be at least this` : 'must be above 0 and below the high-drag area',
        ok ? '' : 'warn'
      );
    } else hintSetter(hints.area_low_m2)('');
  };
  const form = h(
    'form',
    { class: 'stack editor', novalidate: true, id: `${p}-form`, 'aria-label': satellite ? `Edit satellite ${satellite.name}` : 'New satellite' },
    h(
      'div',
      { class: 'row' },
      field('Name', c.name),
      field('NORAD catalog number (optional)', c.norad_id),
      field('COSPAR id (optional)', c.cospar_id)
    ),
    h(
      'div',
      { class: 'row' },
      withHint('Mass [kg]', c.mass_kg, hints.mass_kg, '0.1 to 1,000,000 kg'),
      withHint('Drag coefficient C_d', c.drag_coefficient, hints.drag_coefficient, '1 to 4 (2.2 typical)'),
      withHint('High-drag area [m²]', c.area_high_m2, hints.area_high_m2, 'area/mass 0.0001–0.3 m²/kg'),
      withHint('Low-drag area [m²]', c.area_low_m2, hints.area_low_m2, 'below the high-drag area')
    ),
    h('div', { class: 'row' }, submit),
    status
  );
  form.addEventListener('input', update);
  update();
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    busy(submit, async () => {
      replace(status);
      clearFieldErrors(c);
      try {
        requireRole(satellite ? 'changing a satellite' : 'creating a satellite', 'operator');
        const norad = textOf(c.norad_id);
        const body = {
          name: c.name.value.trim(),
          norad_id: norad === undefined ? null : /^\d+$/.test(norad) ? Number(norad) : norad,
          cospar_id: textOf(c.cospar_id) ?? null,
          mass_kg: numberOf(c.mass_kg),
          drag_coefficient: numberOf(c.drag_coefficient),
          area_high_m2: numberOf(c.area_high_m2),
          area_low_m2: numberOf(c.area_low_m2),
        };
        const saved = await api(satellite ? `/api/v1/satellites/${satellite.id}` : '/api/v1/satellites', { method: satellite ? 'PUT' : 'POST', json: body });
        flash(status, satellite ? `Satellite ${saved.name} (#${saved.id}) saved.` : `Satellite ${saved.name} (#${saved.id}) created.`);
        if (!satellite) {
          form.reset();
          update();
        }
        if (onSaved) await onSaved(saved);
      } catch (err) {
        fieldError(c, err);
        replace(status, errorBox(err, satellite ? 'Not saved' : 'Not created'));
      }
    });
  });
  return form;
}

/** The chief's latest mean orbit {altitude_km, inclination_deg, epoch}, or null without tracking. */
async function latestOrbit(satelliteId, fleet) {
  const row = fleet.find((r) => r.satellite_id === satelliteId);
  if (!row || !row.latest_tracking_epoch) return null;
  const states = await api(`/api/v1/satellites/${satelliteId}/states`, { query: { from: row.latest_tracking_epoch } });
  const s = states[states.length - 1];
  return s ? { altitude_km: s.mean_elements.altitude_km, inclination_deg: s.mean_elements.inclination_deg, epoch: s.epoch } : null;
}

/**
 * The formation form: create (no `formation`) or edit one. `satellites` from /api/v1/satellites,
 * `fleet` from /api/v1/fleet (for the chief's latest tracking). `onSaved(formation)` after the
 * server stored it. Each target's ΔΩ_f and analytic minimum time are shown as the operator types.
 */
export function formationForm({ formation = null, satellites, fleet = [], onSaved } = {}) {
  const p = formation ? `ff-${formation.id}` : 'ff-new';
  const f = formation || {};
  const byId = new Map(satellites.map((s) => [s.id, s]));
  const satOptions = (selected) => [
    h('option', { value: '' }, '— choose —'),
    satellites.map((s) => h('option', { value: String(s.id), selected: s.id === selected }, `${s.name} (#${s.id})`)),
  ];
  const ratio = (s) => s.area_low_m2 / s.area_high_m2;
  const c = {
    name: h('input', { id: `${p}-name`, name: 'name', maxlength: 64, value: f.name || '', autocomplete: 'off' }),
    chief_id: h('select', { id: `${p}-chief`, name: 'chief_id' }, satOptions(f.chief_id ?? satellites[0]?.id)),
    da_min_km: numberInput(`${p}-da-min`, f.da_min_km ?? -10, { max: 0 }),
    da_max_km: numberInput(`${p}-da-max`, f.da_max_km ?? 10, { min: 0 }),
    u_min: numberInput(`${p}-u-min`, f.u_min ?? (satellites[0] ? Math.round(ratio(satellites[0]) * 1000) / 1000 : 0.2), { min: 0, max: 1 }),
    u_max: numberInput(`${p}-u-max`, f.u_max ?? 1, { min: 0, max: 1 }),
    horizon_orbits: numberInput(`${p}-horizon`, f.horizon_orbits ?? 1500, { min: 2, step: 1 }),
    altitude_floor_km: numberInput(`${p}-floor`, f.altitude_floor_km ?? 250, { min: 0 }),
    placement: h(
      'select',
      { id: `${p}-placement`, name: 'placement' },
      h('option', { value: 'argument_of_latitude', selected: (f.placement || 'argument_of_latitude') === 'argument_of_latitude' }, 'centred on an argument of latitude'),
      h('option', { value: 'eclipse_only', selected: f.placement === 'eclipse_only' }, 'in eclipse only')
    ),
    placement_center_deg: numberInput(`${p}-center`, f.placement_center_deg ?? 180, { min: 0, max: 359.999 }),
    objective: h(
      'select',
      { id: `${p}-objective`, name: 'objective' },
      h('option', { value: 'l1', selected: (f.objective || 'l1') === 'l1' }, "the paper's cost (L1)"),
      h('option', { value: 'min_time', selected: f.objective === 'min_time' }, 'minimum time, then least drag')
    ),
    default_attitude: h(
      'select',
      { id: `${p}-default-attitude`, name: 'default_attitude' },
      h('option', { value: 'LOW_DRAG', selected: (f.default_attitude || 'LOW_DRAG') === 'LOW_DRAG' }, 'LOW drag'),
      h('option', { value: 'HIGH_DRAG', selected: f.default_attitude === 'HIGH_DRAG' }, 'HIGH drag')
    ),
    replan_every_hours: numberInput(`${p}-replan-every`, f.replan_every_hours ?? 24, { min: 1, max: 336 }),
    replan_at_utc: h('input', { id: `${p}-replan-at`, name: 'replan_at_utc', value: f.replan_at_utc || '02:00', pattern: '[0-2][0-9]:[0-5][0-9]', placeholder: 'HH:MM' }),
    command_plan_weekday: h('select', { id: `${p}-weekday`, name: 'command_plan_weekday' }, WEEKDAYS.map((d) => h('option', { value: d, selected: d === (f.command_plan_weekday || 'monday') }, d[0].toUpperCase() + d.slice(1)))),
    command_plan_at_utc: h('input', { id: `${p}-cp-at`, name: 'command_plan_at_utc', value: f.command_plan_at_utc || '00:00', pattern: '[0-2][0-9]:[0-5][0-9]', placeholder: 'HH:MM' }),
    command_plan_days: numberInput(`${p}-cp-days`, f.command_plan_days ?? 7, { min: 1, max: 14, step: 1 }),
    min_dwell_s: numberInput(`${p}-dwell`, f.min_dwell_s ?? 120, { min: 0, max: 3600 }),
    eclipse_margin_s: numberInput(`${p}-margin`, f.eclipse_margin_s ?? 30, { min: 0, max: 600 }),
    drift_dtheta_deg: numberInput(`${p}-drift-dtheta`, f.drift_dtheta_deg ?? 0.5, { min: 0 }),
    drift_da_m: numberInput(`${p}-drift-da`, f.drift_da_m ?? 200, { min: 0 }),
    w_theta: numberInput(`${p}-w-theta`, f.w_theta ?? 1, { min: 0 }),
    min_separation_km: numberInput(`${p}-min-separation`, f.min_separation_km ?? 1, { min: 0, max: 1000 }),
    keep_apart: h(
      'select',
      { id: `${p}-keep-apart`, name: 'keep_apart' },
      h('option', { value: 'true', selected: f.keep_apart ?? true }, 'hold pairs apart (or refuse)'),
      h('option', { value: 'false', selected: f.keep_apart === false }, 'flag closer pairs only')
    ),
  };
  // The orbit the feasibility preview is computed at: the chief's latest tracking when it has one.
  const orbit = {
    altitude_km: numberInput(`${p}-preview-altitude`, '', { min: ALTITUDE_RANGE_KM[0], max: ALTITUDE_RANGE_KM[1] }),
    inclination_deg: numberInput(`${p}-preview-inclination`, '', { min: 0, max: 180 }),
  };
  const orbitNote = h('p', { class: 'hint', id: `${p}-orbit-note` });
  const uHint = h('span', { class: 'hint', id: `${p}-u-live` });
  const altitudeHint = h('span', { class: 'hint', id: `${p}-altitude-live` });

  // Members: rows of satellite, Δθ_f, ℓ, and the live feasibility of that target.
  const memberRows = [];
  const membersBody = h('tbody');
  const addMember = (m = {}) => {
    const i = memberRows.length;
    const row = {
      satellite_id: h('select', { id: `${p}-m${i}-satellite`, name: `members[${i}].satellite_id` }, satOptions(m.satellite_id)),
      dtheta_f_deg: numberInput(`${p}-m${i}-dtheta`, m.dtheta_f_deg ?? 0, { min: -180, max: 180 }),
      l: numberInput(`${p}-m${i}-l`, m.l ?? 1, { step: 1, min: -1000, max: 1000 }),
      out: h('td', { class: 'feasibility', id: `${p}-m${i}-feasibility`, 'aria-live': 'polite' }, '…'),
      removed: false,
    };
    const remove = h('button', { type: 'button', 'aria-label': `Remove member ${i + 1}` }, 'Remove');
    const tr = h(
      'tr',
      {},
      h('td', {}, field(`Member ${i + 1}`, row.satellite_id)),
      h('td', {}, field('Δθ_f [deg]', row.dtheta_f_deg)),
      h('td', {}, field('ℓ (whole relative revolutions)', row.l)),
      row.out,
      h('td', {}, remove)
    );
    remove.addEventListener('click', () => {
      row.removed = true;
      tr.remove();
      schedule();
    });
    memberRows.push(row);
    membersBody.append(tr);
  };
  (f.members && f.members.length ? f.members : [{ satellite_id: satellites[1]?.id }]).forEach((m) => addMember(m));
  const addButton = h('button', { type: 'button', id: `${p}-add-member` }, 'Add a member');
  addButton.addEventListener('click', () => {
    addMember({});
    schedule();
  });

  const controls = () => {
    const map = { ...c, members: addButton };
    memberRows.forEach((r, i) => {
      if (r.removed) return;
      // The server numbers members as sent (removed rows are not sent).
      const k = memberRows.filter((x, j) => j < i && !x.removed).length;
      map[`members[${k}].satellite_id`] = r.satellite_id;
      map[`members[${k}].dtheta_f_deg`] = r.dtheta_f_deg;
      map[`members[${k}].l`] = r.l;
    });
    return map;
  };

  // The formation as the form has it: what is saved, and what the plan preview plans.
  const bodyOf = () => {
    const body = {
      name: c.name.value.trim(),
      chief_id: Number(c.chief_id.value) || undefined,
      members: memberRows
        .filter((r) => !r.removed)
        .map((r) => ({ satellite_id: Number(r.satellite_id.value) || undefined, dtheta_f_deg: numberOf(r.dtheta_f_deg), l: numberOf(r.l) })),
      placement: c.placement.value,
      objective: c.objective.value,
      keep_apart: c.keep_apart.value === 'true',
      default_attitude: c.default_attitude.value,
      replan_at_utc: textOf(c.replan_at_utc),
      command_plan_weekday: c.command_plan_weekday.value,
      command_plan_at_utc: textOf(c.command_plan_at_utc),
    };
    for (const k of ['da_min_km', 'da_max_km', 'u_min', 'u_max', 'horizon_orbits', 'altitude_floor_km', 'placement_center_deg', 'replan_every_hours', 'command_plan_days', 'min_dwell_s', 'eclipse_margin_s', 'drift_dtheta_deg', 'drift_da_m', 'w_theta', 'min_separation_km']) {
      body[k] = numberOf(c[k]);
    }
    return body;
  };

  // The live plan: the whole formation's LP solved by the server from the tracking as it stands
  // (nothing stored), as the targets change. Debounced longer than the hints, and only the answer
  // to the latest form counts.
  const planOut = h('div', { class: 'plan-preview', id: `${p}-plan-preview`, 'aria-live': 'polite' });
  let planGeneration = 0;
  let planTimer = null;
  const schedulePlan = () => {
    clearTimeout(planTimer);
    planTimer = setTimeout(planPreview, 600);
  };
  // Solved only while the editor is on screen and once it matters: as the operator edits, and
  // for a stored formation when its editor is opened (a page that merely holds a collapsed
  // editor, or the empty new-formation form, plans nothing).
  let planPending = Boolean(formation);
  document.addEventListener(
    'toggle',
    (e) => {
      if (planPending && e.target.open && e.target.contains(form)) planPreview();
    },
    true
  );
  const planPreview = async (retry = true) => {
    if (!form.isConnected || form.offsetParent === null) {
      planPending = true;
      return;
    }
    planPending = false;
    if (!hasRole('operator')) {
      replace(planOut, h('span', { class: 'muted' }, 'The live plan needs the operator role.'));
      return;
    }
    const gen = ++planGeneration;
    // The name is the save's business, not the plan's.
    const body = { ...bodyOf(), name: c.name.value.trim() || formation?.name || 'preview' };
    if (!body.chief_id || !body.members.length) {
      replace(planOut, h('span', { class: 'muted' }, 'Choose a chief and a member to see the plan.'));
      return;
    }
    planOut.dataset.state = 'solving';
    planOut.classList.add('stale');
    try {
      const v = await api(formation ? `/api/v1/formations/${formation.id}/plan-preview` : '/api/v1/plan-preview', { method: 'POST', json: body });
      if (gen !== planGeneration) return;
      planOut.dataset.state = 'solved';
      planOut.classList.remove('stale');
      if (v.maneuver_orbits !== null) planOut.dataset.maneuverOrbits = String(v.maneuver_orbits);
      else delete planOut.dataset.maneuverOrbits;
      const mt = v.minimum_time;
      planOut.dataset.objective = v.objective_kind;
      replace(
        planOut,
        h('strong', {}, 'Plan from now: '),
        v.maneuver_orbits !== null
          ? h('span', { class: 'plan-preview-time' }, `the maneuver ends after ${num(v.maneuver_orbits, 0, 'orbits')} = ${num(v.maneuver_days, 1, 'days')} (${utc(v.predicted_completion, { seconds: false })})`)
          : h('span', { class: 'bad-text' }, `the members do not all settle within the ${v.horizon_orbits}-orbit horizon`),
        mt
          ? h(
              'span',
              { class: 'plan-preview-compare' },
              h('br'),
              mt.l1_maneuver_orbits !== null
                ? `Minimum time: ${num(mt.l1_maneuver_orbits - mt.arrival_orbits, 0, 'orbits')} sooner than the paper's cost would settle (orbit ${num(mt.l1_maneuver_orbits, 0)}), at a paper cost ${num((100 * (v.paper_cost - mt.l1_paper_cost)) / mt.l1_paper_cost, 2, '%')} higher.`
                : "Minimum time: the paper's cost would not settle within the horizon."
            )
          : null,
        v.kept_apart.length
          ? h(
              'span',
              { class: 'plan-preview-kept' },
              h('br'),
              `Kept at least ${num(numberOf(c.min_separation_km), 3, 'km')} apart: ${v.kept_apart.map(([a, b]) => `${byId.get(a)?.name ?? `#${a}`} – ${byId.get(b)?.name ?? `#${b}`}`).join(', ')} (held short of a place along the track they had no need to pass).`
            )
          : null,
        v.lowest_altitude_km !== null
          ? h(
              'span',
              { class: v.floor_limited.length ? 'plan-preview-floor hint-warn' : 'plan-preview-floor' },
              h('br'),
              `Lowest mean altitude ${num(v.lowest_altitude_km, 1, 'km')} (floor ${num(v.altitude_floor_km, 1, 'km')}${v.floor_limited.length ? ', which limits the plan' : ''}); ${num(v.lifetime_months, 1)} months to re-entry after it in LOW drag at the expected solar activity${v.reentry_at ? ` (${utc(v.reentry_at, { seconds: false })}${v.lifetime_after_maneuver_months !== null ? `, ${num(v.lifetime_after_maneuver_months, 1)} months after the maneuver` : ''})` : ''}.`,
              v.floor_until ? ` LOW drag alone reaches the floor within the plan: it is held to the maneuver's end, orbit ${v.floor_until.until_orbits}.` : '',
              v.horizon_cut ? ` Planned over ${v.horizon_cut.horizon_orbits} of the formation's ${v.horizon_cut.formation_horizon_orbits} orbits: a satellite leaves the atmosphere model (150 km) before.` : ''
            )
          : null,
        h('br'),
        h('span', { class: 'hint' }, mt ? `Searched in ${num(mt.search_time_ms, 0, 'ms')} (${mt.arrival_tests} arrival LPs and both plans) from tracking ${duration(v.tracking_age_s)} old; not saved until you save the formation.` : `Solved in ${num(v.solve_time_ms, 1, 'ms')} from tracking ${duration(v.tracking_age_s)} old; not saved until you save the formation.`)
      );
    } catch (e) {
      if (gen !== planGeneration) return;
      if (e.status === 503 && retry) {
        setTimeout(() => gen === planGeneration && planPreview(false), 1000);
        return;
      }
      planOut.dataset.state = 'refused';
      planOut.classList.remove('stale');
      delete planOut.dataset.maneuverOrbits;
      replace(planOut, h('strong', {}, 'Plan from now: '), h('span', { class: 'bad-text' }, `${e.title}${e.detail ? `: ${e.detail}` : ''}`));
    }
  };

  // Slot allocation: the members' targets as slots, each member given the one that ends the
  // maneuver soonest (the server plans both orders); applied to the rows only when asked.
  const slotsButton = h('button', { type: 'button', id: `${p}-choose-slots` }, 'Choose slots');
  const slotsOut = h('div', { class: 'slot-allocation', id: `${p}-slot-allocation`, 'aria-live': 'polite' });
  const nameOf = (id) => byId.get(id)?.name ?? `#${id}`;
  slotsButton.addEventListener('click', async () => {
    const body = { ...bodyOf(), name: c.name.value.trim() || formation?.name || 'preview' };
    if (!body.chief_id || body.members.length < 2) {
      replace(slotsOut, h('span', { class: 'muted' }, 'Slots need a chief and at least two members.'));
      return;
    }
    slotsOut.dataset.state = 'solving';
    replace(slotsOut, h('span', { class: 'muted' }, 'Planning both orders…'));
    try {
      // The live plan may hold the planner (503): wait for it, a second at a time, for up to 30 s.
      const ask = async () => {
        for (let attempt = 0; ; attempt += 1) {
          try {
            return await api(formation ? `/api/v1/formations/${formation.id}/slot-allocation` : '/api/v1/slot-allocation', { method: 'POST', json: body });
          } catch (e) {
            if (e.status !== 503 || attempt >= 30) throw e;
            await new Promise((resolve) => setTimeout(resolve, 1000));
          }
        }
      };
      const v = await busy(slotsButton, ask);
      slotsOut.dataset.state = v.taken;
      const settles = (o) => (o === null ? 'never within the horizon' : `at orbit ${num(o, 0)}`);
      const rows = v.members.map((m) =>
        h(
          'tr',
          {},
          h('td', {}, nameOf(m.satellite_id)),
          h('td', {}, `slot ${m.given_slot}`),
          h('td', { class: m.slot === m.given_slot ? '' : 'changed' }, `slot ${m.slot}: Δθ_f ${num(m.dtheta_f_deg, 3, '°')}, ℓ ${m.l}`),
          h('td', {}, num(m.minimum_orbits, 1, 'orbits'))
        )
      );
      const live = memberRows.filter((r) => !r.removed);
      const apply = h('button', { type: 'button', id: `${p}-apply-slots` }, 'Apply to the members');
      apply.addEventListener('click', () => {
        v.members.forEach((m, j) => {
          if (!live[j] || Number(live[j].satellite_id.value) !== m.satellite_id) return;
          live[j].dtheta_f_deg.value = String(m.dtheta_f_deg);
          live[j].l.value = String(m.l);
        });
        replace(slotsOut, h('span', { class: 'hint' }, 'Slots applied to the members; save the formation to keep them.'));
        schedule();
      });
      replace(
        slotsOut,
        h('strong', {}, v.taken === 'chosen' ? `Allocated: settles ${settles(v.chosen_maneuver_orbits)}, ${num(v.gain_orbits, 0, 'orbits')} (${num(v.gain_days, 1, 'days')}) sooner than the given order (${settles(v.given_maneuver_orbits)}).` : `The given order is kept: it settles ${settles(v.given_maneuver_orbits)}${v.chosen_maneuver_orbits !== v.given_maneuver_orbits ? `, the pairwise choice ${settles(v.chosen_maneuver_orbits)}` : ''}.`),
        h('div', { class: 'table-wrap' }, h('table', {}, h('thead', {}, h('tr', {}, h('th', { scope: 'col' }, 'Member'), h('th', { scope: 'col' }, 'Given'), h('th', { scope: 'col' }, 'Takes'), h('th', { scope: 'col' }, 'Minimum time alone'))), h('tbody', {}, rows))),
        v.unchecked ? h('p', { class: 'hint-warn' }, `The allocation could not be planned (${v.unchecked}): the given order is kept.`) : null,
        h('span', { class: 'hint' }, `Latest pairwise minimum ${num(v.bottleneck_orbits, 1, 'orbits')} against ${num(v.given_bottleneck_orbits, 1, 'orbits')} in the given order (each member alone against the chief: a lower bound). From tracking ${duration(v.plan.tracking_age_s)} old; nothing is saved.`),
        v.taken === 'chosen' ? h('div', { class: 'row' }, apply) : null
      );
    } catch (e) {
      slotsOut.dataset.state = 'refused';
      replace(slotsOut, h('span', { class: 'bad-text' }, `${e.title}${e.detail ? `: ${e.detail}` : ''}`));
    }
  });

  let generation = 0;
  let chiefOrbitFor = null;
  let timer = null;
  const schedule = () => {
    clearTimeout(timer);
    timer = setTimeout(preview, 250);
    schedulePlan();
  };
  const preview = async () => {
    const gen = ++generation;
    const chief = byId.get(Number(c.chief_id.value));
    // Client-side hints on u and the altitude.
    const chosen = [chief, ...memberRows.filter((r) => !r.removed).map((r) => byId.get(Number(r.satellite_id.value)))].filter(Boolean);
    const uMin = numberOf(c.u_min);
    const uMax = numberOf(c.u_max);
    if (chosen.length) {
      const need = Math.max(...chosen.map(ratio));
      const bad = (uMin !== undefined && uMin < need - 1e-12) || (uMax !== undefined && uMax > 1);
      hintSetter(uHint)(
        `LOW_DRAG flies u = ${chosen.map((s) => `${num(ratio(s), 3)} (${s.name})`).join(', ')}: u_min ≥ ${num(need, 3)}, u_max ≤ 1 (HIGH_DRAG).${bad ? ' The server will refuse these bounds.' : ''}`,
        bad ? 'warn' : ''
      );
    } else hintSetter(uHint)('');
    if (chief && chiefOrbitFor !== chief.id) {
      chiefOrbitFor = chief.id;
      try {
        const o = await latestOrbit(chief.id, fleet);
        if (gen !== generation && chiefOrbitFor !== chief.id) return;
        if (o) {
          orbit.altitude_km.value = o.altitude_km.toFixed(2);
          orbit.inclination_deg.value = o.inclination_deg.toFixed(3);
          orbitNote.textContent = `From ${chief.name}’s latest tracking (${utc(o.epoch)}). Change them to explore; the server checks the formation at the chief’s tracked orbit.`;
        } else {
          if (!orbit.altitude_km.value) orbit.altitude_km.value = '440';
          if (!orbit.inclination_deg.value) orbit.inclination_deg.value = '51.5';
          orbitNote.textContent = `${chief.name} has no tracking yet: the preview assumes this orbit; the server checks the targets once the chief is tracked.`;
        }
      } catch (e) {
        orbitNote.textContent = `The chief’s tracking could not be read (${e.title || e.message}).`;
      }
    }
    const alt = numberOf(orbit.altitude_km);
    const inc = numberOf(orbit.inclination_deg);
    const altOk = alt !== undefined && alt >= ALTITUDE_RANGE_KM[0] && alt <= ALTITUDE_RANGE_KM[1];
    hintSetter(altitudeHint)(altOk ? '' : `the model covers ${ALTITUDE_RANGE_KM[0]}–${ALTITUDE_RANGE_KM[1]} km`, altOk ? '' : 'warn');
    const horizon = numberOf(c.horizon_orbits);
    await Promise.all(
      memberRows
        .filter((r) => !r.removed)
        .map(async (r) => {
          const query = {
            altitude_km: alt,
            inclination_deg: inc,
            mass_kg: chief?.mass_kg,
            drag_coefficient: chief?.drag_coefficient,
            area_high_m2: chief?.area_high_m2,
            u_min: uMin,
            u_max: uMax,
            dtheta_f_deg: numberOf(r.dtheta_f_deg) ?? 0,
            l: numberOf(r.l) ?? 0,
            da_min_km: numberOf(c.da_min_km),
            da_max_km: numberOf(c.da_max_km),
          };
          if (alt === undefined || inc === undefined) {
            replace(r.out, h('span', { class: 'muted' }, 'needs the orbit above'));
            return;
          }
          try {
            const v = await api('/api/v1/feasibility', { query });
            if (gen !== generation) return;
            const t = v.target;
            delete r.out.dataset.minOrbits;
            r.out.dataset.draanFDeg = String(t.draan_f_deg);
            if (t.reachable) r.out.dataset.minOrbits = String(t.orbits);
            const need = t.reachable ? Math.ceil(t.orbits) + 1 : null;
            const short = need !== null && horizon !== undefined && horizon < need;
            replace(
              r.out,
              h('span', { class: 'feasibility-draan' }, `ΔΩ_f = ${num(t.draan_f_deg, 4, 'deg')}`),
              h('br'),
              t.reachable
                ? h('span', { class: 'feasibility-time' }, `minimum ${num(t.orbits, 1, 'orbits')} = ${num(t.days, 1, 'days')} (${duration(t.time_s)})`)
                : h('span', { class: 'bad-text' }, 'not reachable within these Δa bounds'),
              short ? [h('br'), h('span', { class: 'hint-warn' }, `the horizon must be at least ${need} orbits`)] : null
            );
          } catch (e) {
            if (gen !== generation) return;
            replace(r.out, h('span', { class: 'bad-text' }, `${e.title}${e.detail ? `: ${e.detail}` : ''}`));
          }
        })
    );
  };

  const submit = h('button', { type: 'submit', class: 'primary' }, formation ? `Save ${formation.name}` : 'Create formation');
  guard(submit, formation ? 'changing a formation' : 'creating a formation', 'operator');
  const status = h('div', { 'aria-live': 'polite', class: 'form-status' });
  const withLive = (label, el, live, hint) => {
    const x = field(label, el, hint);
    x.append(live);
    return x;
  };
  const form = h(
    'form',
    { class: 'stack editor', novalidate: true, id: `${p}-form`, 'aria-label': formation ? `Edit formation ${formation.name}` : 'New formation' },
    h('div', { class: 'row' }, field('Formation name', c.name), field('Chief', c.chief_id, 'the reference satellite; targets are relative to it')),
    h(
      'fieldset',
      {},
      h('legend', {}, 'Members and their targets Δθ* = Δθ_f + 360°·ℓ'),
      h('div', { class: 'row' }, withLive('Preview altitude [km]', orbit.altitude_km, altitudeHint), field('Preview inclination [deg]', orbit.inclination_deg)),
      orbitNote,
      h('div', { class: 'table-wrap' }, h('table', { class: 'members-table' }, h('thead', {}, h('tr', {}, h('th', { scope: 'col' }, 'Satellite'), h('th', { scope: 'col' }, 'Δθ_f'), h('th', { scope: 'col' }, 'ℓ'), h('th', { scope: 'col' }, 'Feasibility (ΔΩ_f = k4 (Δθ_f + 2πℓ), analytic minimum time)'), h('th', { scope: 'col' }, h('span', { class: 'visually-hidden' }, 'Remove')))), membersBody)),
      h('div', { class: 'row' }, addButton, hasRole('operator') ? slotsButton : null),
      slotsOut,
      planOut,
      h('p', { class: 'hint' }, 'The minimum time is the analytic bang-bang bound (full differential drag, hold at the Δa bound): the horizon must exceed it. With HIGH drag in eclipse only, the server bounds u by the eclipse and may ask for more.')
    ),
    h(
      'div',
      { class: 'row' },
      field('Δa lower bound [km]', c.da_min_km, '≤ 0'),
      field('Δa upper bound [km]', c.da_max_km, '≥ 0'),
      withLive('u_min', c.u_min, uHint),
      field('u_max', c.u_max, '≤ 1'),
      field('Horizon [orbits]', c.horizon_orbits),
      field('Altitude floor [km]', c.altitude_floor_km),
      field('Plans minimize', c.objective),
      field('Minimum separation [km]', c.min_separation_km),
      field('Closer pairs', c.keep_apart)
    ),
    h('div', { class: 'row' }, field('HIGH-drag placement', c.placement), field('Centre argument of latitude [deg]', c.placement_center_deg, '180: descending node'), field('Attitude without commands', c.default_attitude)),
    h(
      'details',
      { class: 'advanced' },
      h('summary', {}, 'Schedule, command windows and drift limits'),
      h('div', { class: 'row' }, field('Re-plan every [h]', c.replan_every_hours), field('Re-plan at (UTC, HH:MM)', c.replan_at_utc), field('Command plan weekday', c.command_plan_weekday), field('Command plan at (UTC, HH:MM)', c.command_plan_at_utc), field('Command plan length [days]', c.command_plan_days)),
      h('div', { class: 'row' }, field('Minimum dwell [s]', c.min_dwell_s), field('Eclipse margin [s]', c.eclipse_margin_s), field('Drift limit Δθ [deg]', c.drift_dtheta_deg), field('Drift limit Δa [m]', c.drift_da_m), field('Weight w_θ', c.w_theta))
    ),
    h('div', { class: 'row' }, submit),
    status
  );
  form.addEventListener('input', schedule);
  // A new chief brings its own tracked orbit into the preview (preview() compares the chief).
  form.addEventListener('change', schedule);
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    busy(submit, async () => {
      replace(status);
      const map = controls();
      clearFieldErrors(map);
      try {
        requireRole(formation ? 'changing a formation' : 'creating a formation', 'operator');
        const saved = await api(formation ? `/api/v1/formations/${formation.id}` : '/api/v1/formations', { method: formation ? 'PUT' : 'POST', json: bodyOf() });
        flash(status, formation ? `Formation ${saved.name} (#${saved.id}) saved; command plans made before it are now outdated.` : `Formation ${saved.name} (#${saved.id}) created.`);
        if (onSaved) await onSaved(saved);
      } catch (err) {
        fieldError(map, err);
        replace(status, errorBox(err, formation ? 'Not saved' : 'Not created'));
      }
    });
  });
  preview();
  return form;
}
