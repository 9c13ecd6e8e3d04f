// Feasibility explorer: altitude and inclination in; ΔΩ per revolution of Δθ, the linear
// coefficients and the minimum maneuver time for a chosen target out.

import { api } from '../api.js';
import { chart, joinSeries } from '../charts.js';
import { busy, errorBox, facts, field, h, replace, section } from '../dom.js';
import { duration, num, sci } from '../format.js';
import { achievableLines } from '../physics.js';
import { setParams } from '../routes.js';

const INPUTS = [
  // name, label, unit, default, attrs
  ['altitude_km', 'Altitude', 'km', 440, { min: 100, max: 1000, step: 'any', required: true }],
  ['inclination_deg', 'Inclination', 'deg', 51.5, { min: 0, max: 180, step: 'any', required: true }],
  ['dtheta_f_deg', 'Target Δθ_f (final along-track angle)', 'deg', 0, { min: -180, max: 180, step: 'any' }],
  ['l', 'Whole relative revolutions ℓ', '', 1, { min: -50, max: 50, step: 1 }],
  ['da_min_km', 'Δa lower bound', 'km', -10, { max: 0, step: 'any' }],
  ['da_max_km', 'Δa upper bound', 'km', 10, { min: 0, step: 'any' }],
];
const SPACECRAFT = [
  ['mass_kg', 'Mass', 'kg', 1.5],
  ['drag_coefficient', 'Drag coefficient C_d', '', 2.2],
  ['area_high_m2', 'High-drag area', 'm²', 0.075],
  ['u_min', 'u_min (low/high drag ratio)', '', 0.2],
  ['u_max', 'u_max', '', 1.0],
];

export async function render(root, params) {
  const controls = {};
  const mk = ([name, label, unit, def, attrs = {}]) => {
    const input = h('input', { id: `fz-${name}`, name, type: 'number', step: 'any', ...attrs, value: params[name] ?? String(def) });
    controls[name] = input;
    return field(unit ? `${label} [${unit}]` : label, input);
  };
  const submit = h('button', { type: 'submit', class: 'primary' }, 'Compute');
  const out = h('div', { 'aria-live': 'polite' });
  const chartBox = h('div', { class: 'chart-box' });
  const form = h(
    'form',
    { class: 'stack' },
    h('div', { class: 'row' }, INPUTS.slice(0, 2).map(mk)),
    h('fieldset', {}, h('legend', {}, 'Target'), h('div', { class: 'row' }, INPUTS.slice(2).map(mk))),
    h('details', {}, h('summary', {}, 'Spacecraft (default: the paper’s 1.5 kg CubeSat)'), h('div', { class: 'row' }, SPACECRAFT.map(mk))),
    h('div', { class: 'row' }, submit)
  );
  root.append(section('Orbit and target', form), section('Result', out), section('Achievable set', chartBox));

  const compute = async () => {
    const v = Object.fromEntries(Object.entries(controls).map(([k, el]) => [k, el.value.trim()]));
    for (const [k, el] of Object.entries(controls)) {
      if (el.value.trim() !== '' && !Number.isFinite(Number(el.value))) {
        replace(out, errorBox({ title: 'Not a number', detail: `${el.labels[0]?.textContent || k} must be a number.`, field: k }));
        el.focus();
        return;
      }
    }
    setParams(v);
    const query = {};
    for (const k of ['altitude_km', 'inclination_deg', 'dtheta_f_deg', 'l', 'da_min_km', 'da_max_km', ...SPACECRAFT.map((s) => s[0])]) if (v[k] !== '') query[k] = v[k];
    if (query.dtheta_f_deg === undefined && query.l === undefined) query.l = 0;
    let f;
    try {
      f = await api('/api/v1/feasibility', { query });
    } catch (e) {
      replace(out, errorBox(e, 'The server refused these inputs'));
      if (e.field && controls[e.field]) controls[e.field].setAttribute('aria-invalid', 'true');
      replace(chartBox);
      return;
    }
    for (const el of Object.values(controls)) el.removeAttribute('aria-invalid');
    const dthetaF = Number(v.dtheta_f_deg || 0);
    const l = Math.round(Number(v.l || 0));
    // The server computes the target's ΔΩ_f and minimum maneuver (flight_dynamics::minimum_maneuver).
    const mm = f.target;
    const target = mm.target_dtheta_deg;
    replace(
      out,
      h(
        'div',
        { class: 'grid2' },
        h(
          'div',
          {},
          h('h3', {}, 'At this orbit'),
          facts([
            ['ΔΩ per revolution of Δθ', h('strong', { id: 'fz-draan-per-rev' }, num(f.draan_per_revolution_deg, 4, 'deg'))],
            ['k4 = ΔΩ / Δθ', sci(f.k4, 4)],
            ['Orbital period', `${num(f.period_s, 1, 's')} (${num(f.period_s / 60, 2, 'min')})`],
            ['Model density (Vallado)', sci(f.density_kg_m3, 3, 'kg/m³')],
            ['Model decay per orbit at full drag (altitude lost at u = u_max)', num(f.decay_per_orbit_full_drag_m, 2, 'm/orbit')],
            ['Model differential decay per orbit (altitude lost at u_max minus at u_min)', num(f.differential_decay_per_orbit_m, 2, 'm/orbit')],
            ['k1', sci(f.k1_rad_per_m_s, 4, 'rad/(m·s)')],
            ['k2', sci(f.k2_rad_per_m_s, 4, 'rad/(m·s)')],
            ['k3', sci(f.k3_m_per_s, 4, 'm/s')],
          ])
        ),
        h(
          'div',
          {},
          h('h3', {}, `Target Δθ* = Δθ_f + 360°·ℓ = ${num(target, 2, 'deg')}`),
          facts([
            ['Reachable ΔΩ_f = k4 (Δθ_f + 2πℓ)', h('strong', {}, num(mm.draan_f_deg, 4, 'deg'))],
            [
              'Minimum maneuver time',
              h(
                'strong',
                { id: 'fz-min-time' },
                mm.reachable ? `${num(mm.orbits, 1, 'orbits')} = ${num(mm.days, 1, 'days')} (${duration(mm.time_s)})` : 'not reachable with these Δa bounds'
              ),
            ],
            ['Peak |Δa| on the way', mm.reachable ? num(mm.peak_abs_da_km, 3, 'km') : '—'],
            ['Reaches the Δa bound', mm.reaches_da_bound ? 'yes (holds at the bound)' : 'no (two ramps)'],
          ]),
          h('p', { class: 'hint' }, 'Analytic bang-bang minimum (descend at full differential drag, hold at the Δa bound if reached, come back): a lower bound for any plan; set the formation’s horizon above it.')
        )
      )
    );
    replace(chartBox);
    const lo = Math.min(0, l) - 1;
    const hi = Math.max(0, l) + 1;
    const ls = [];
    for (let k = lo; k <= hi; k++) ls.push(k);
    const lines = achievableLines(f.k4, ls);
    const parts = [...lines.map((ln) => ({ x: ln.x, y: ln.y })), { x: [dthetaF], y: [f.k4 * target] }];
    const j = joinSeries(parts);
    chart(chartBox, {
      title: 'ΔΩ_f = k4 (Δθ_f + 2πℓ)',
      xTime: false,
      x: j.x,
      xLabel: 'Δθ_f (wrapped) [deg]',
      xUnit: 'deg',
      yLabel: 'ΔΩ_f',
      unit: 'deg',
      digits: 4,
      series: [
        ...lines.map((ln, i) => ({ label: `ℓ = ${ln.l}`, y: j.ys[i], color: '#8a94a6', width: ln.l === l ? 2.5 : 1, dash: ln.l === l ? undefined : [4, 4] })),
        { label: 'Target', y: j.ys[lines.length], color: '#c2271f', line: false, points: true, pointSize: 11 },
      ],
    });
  };
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    busy(submit, compute);
  });
  await compute();
}
