// Satellite: one satellite's fields, its drag-factor estimates (f = true decay / model decay of
// mean a, from its tracking against the attitude on board) as a chart of f with its ±1σ band over
// the estimates' epochs and a table, and, for operators, Estimate now.

import { api } from '../api.js';
import { chart } from '../charts.js';
import { badge, busy, errorBox, facts, field, flash, h, replace, section, table } from '../dom.js';
import { duration, num, relative, serviceNow, toSeconds, utc } from '../format.js';
import { href, setParams } from '../routes.js';
import { guard, requireRole } from '../session.js';

/** How far from a plan's start an estimate is used (the server's ops::drag::DRAG_FACTOR_MAX_AGE_S). */
const USED_WITHIN_S = 3 * 86400;
/** The loosest estimate plans use, 1σ (the server's ops::drag::DRAG_FACTOR_MAX_SIGMA). */
const USED_UP_TO_SIGMA = 0.05;

export async function render(root, params = {}) {
  const satellites = await api('/api/v1/satellites');
  if (!satellites.length) {
    root.append(h('p', { class: 'empty', id: 'no-satellites' }, 'No satellites yet: create one on the ', h('a', { href: href('fleet') }, 'Fleet page'), '.'));
    return;
  }
  // No id: the first satellite. An id that names none: said so, never another satellite's page.
  const asked = params.id === undefined || params.id === '' ? null : String(params.id);
  const wanted = asked === null ? satellites[0].id : /^[1-9][0-9]*$/.test(asked) ? Number(asked) : NaN;
  const sat = satellites.find((s) => s.id === wanted) || null;
  if (sat) setParams({ id: sat.id });
  const select = h(
    'select',
    { id: 'satellite-picker', name: 'satellite' },
    sat ? null : h('option', { value: '', selected: true, disabled: true }, 'Choose a satellite'),
    satellites.map((s) => h('option', { value: String(s.id), selected: !!sat && s.id === sat.id }, `${s.name} (#${s.id})`))
  );
  select.addEventListener('change', () => {
    location.hash = href('satellite', { id: select.value });
  });
  root.append(h('div', { class: 'row picker' }, field('Satellite', select)));
  if (!sat) {
    root.append(
      errorBox(
        {
          title: Number.isNaN(wanted) ? 'Not a satellite id' : 'No such satellite',
          detail: Number.isNaN(wanted)
            ? `“${asked}” in the address is not a satellite id (a whole number such as 1). Choose a satellite above, or open one from the Fleet page.`
            : `There is no satellite #${wanted}: it may have been deleted. Choose a satellite above, or open one from the Fleet page.`,
        },
        'Satellite'
      ),
      h('p', {}, h('a', { href: href('fleet') }, 'Back to the Fleet page'))
    );
    return;
  }

  root.append(
    section(
      sat.name,
      facts([
        ['NORAD', sat.norad_id ?? '—'],
        ['Mass', num(sat.mass_kg, 3, 'kg')],
        ['C_d', num(sat.drag_coefficient, 2)],
        ['Area HIGH_DRAG / LOW_DRAG', `${num(sat.area_high_m2, 4, 'm²')} / ${num(sat.area_low_m2, 4, 'm²')}`],
      ])
    )
  );

  const status = h('div', { 'aria-live': 'polite', id: 'drag-status' });
  const latestBox = h('div', { id: 'drag-latest' });
  const chartBox = h('div', { class: 'chart-box', id: 'drag-chart' });
  const tableBox = h('div', { id: 'drag-table' });
  const estimate = guard(h('button', { type: 'button', id: 'drag-estimate-now', class: 'primary' }, 'Estimate now'), 'estimating the drag factor', 'operator');
  root.append(
    section(
      'Drag factor',
      h(
        'p',
        { class: 'hint' },
        'f = the decay of mean a the tracking measured over the decay the model predicts for the attitude on board (the exported command plans; the formation’s default attitude where none covered it), fitted over the 3 days before the latest tracking. f > 1: the satellite decays faster than modelled (denser air, or more drag area). ',
        `Plans and command plans scale the satellite’s decay by its latest estimate while that is within ${duration(USED_WITHIN_S)} of their start; estimates are made here (or by POST), not by the nightly re-plan.`
      ),
      h('div', { class: 'row' }, estimate),
      status,
      latestBox,
      chartBox,
      tableBox
    )
  );

  // The newest stored estimate's id: a request that finds the same fit gets it back (nothing new).
  let latestId = null;
  const show = (list) => {
    latestId = list.length ? list[list.length - 1].id : null;
    replace(latestBox);
    replace(chartBox);
    replace(tableBox);
    if (!list.length) {
      chartBox.append(h('p', { class: 'empty' }, 'No drag estimates yet. An estimate needs at least 5 tracking epochs within 3 days and the satellite in a formation (its attitude on board known).'));
      return;
    }
    const last = list[list.length - 1];
    const age = serviceNow() - toSeconds(last.epoch);
    latestBox.append(
      facts([
        ['Latest', `f = ${num(last.factor, 4)} ± ${num(last.sigma, 4)} (1σ)`],
        ['Its epoch (UTC)', `${utc(last.epoch)} (${relative(last.epoch)})`],
        [
          'Used by plans',
          age > USED_WITHIN_S
            ? badge('too old', 'warn', `older than ${duration(USED_WITHIN_S)}: plans use the model's decay`)
            : last.sigma > USED_UP_TO_SIGMA
              ? badge('too uncertain', 'warn', `1σ above ${num(USED_UP_TO_SIGMA, 2)}: plans use the model's decay`)
              : badge('recent', 'ok'),
        ],
        ['Fit', `${last.points_used} epochs over ${duration(last.span_s)}, residual RMS ${num(last.residual_rms_m, 1, 'm')}, χ²/ν ${num(last.chi2_reduced, 2)}`],
      ])
    );
    const x = list.map((e) => toSeconds(e.epoch));
    // Estimates at one epoch only: no band to fill, so the band's edges are drawn as points.
    const lone = new Set(x).size === 1;
    chart(chartBox, {
      title: `Drag factor of ${sat.name}`,
      x,
      yLabel: 'f (true / model decay)',
      digits: 4,
      // The ±1σ band filled between its edges.
      series: [
        { label: 'f', y: list.map((e) => e.factor), points: true },
        { label: 'f + 1σ', y: list.map((e) => e.factor + e.sigma), color: '#7a8ca3', width: 1, points: lone, pointSize: 5 },
        { label: 'f − 1σ', y: list.map((e) => e.factor - e.sigma), color: '#7a8ca3', width: 1, points: lone, pointSize: 5 },
      ],
      fillBetween: [{ upper: 1, lower: 2, color: 'rgba(31, 99, 180, 0.12)' }],
      yLines: [{ y: 1, label: 'model (f = 1)', color: '#25822f', dash: [2, 4] }],
    });
    tableBox.append(
      table(
        [
          { label: 'Epoch (UTC)', cell: (e) => utc(e.epoch) },
          { label: 'f', num: true, cell: (e) => num(e.factor, 4) },
          { label: '1σ', num: true, cell: (e) => num(e.sigma, 4) },
          { label: 'Epochs', num: true, cell: (e) => String(e.points_used) },
          { label: 'Span', cell: (e) => duration(e.span_s) },
          { label: 'Residual RMS', num: true, cell: (e) => num(e.residual_rms_m, 1, 'm') },
          { label: 'By', cell: (e) => e.created_by },
        ],
        [...list].reverse(),
        { caption: 'Drag estimates, newest first' }
      )
    );
  };
  const load = async () => {
    try {
      show(await api(`/api/v1/satellites/${sat.id}/drag-estimates`));
    } catch (e) {
      replace(chartBox, errorBox(e, 'The drag estimates could not be loaded'));
    }
  };
  estimate.addEventListener('click', () =>
    busy(estimate, async () => {
      try {
        requireRole('estimating the drag factor', 'operator');
        const before = latestId;
        const e = await api(`/api/v1/satellites/${sat.id}/drag-estimates`, { method: 'POST' });
        flash(
          status,
          e.id === before
            ? `No new tracking or attitude since estimate #${e.id}: the same fit, f = ${num(e.factor, 4)} ± ${num(e.sigma, 4)} up to ${utc(e.epoch)}; nothing stored.`
            : `Estimated f = ${num(e.factor, 4)} ± ${num(e.sigma, 4)} from ${e.points_used} tracking epochs up to ${utc(e.epoch)}.`
        );
        await load();
      } catch (err) {
        replace(status, errorBox(err, 'No estimate'));
      }
    })
  );
  await load();
}
