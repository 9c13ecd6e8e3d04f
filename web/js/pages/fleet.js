// Fleet: every satellite, its latest tracking and age (stale past 72 h), mean altitude, decay
// rate, the attitude commanded by the command plan on board; the forms that create and edit
// satellites and create formations (also on an empty fleet). An alarm's link marks its satellite
// (#/fleet?satellite=ID).

import { api } from '../api.js';
import { chart, joinSeries } from '../charts.js';
import { badge, errorBox, h, replace, section, table } from '../dom.js';
import { formationForm, satelliteForm } from '../editors.js';
import { DECAY_RATE, decayRate, duration, mode, num, plural, relative, toSeconds, utc } from '../format.js';
import { href } from '../routes.js';
import { STALE_TEXT, isStale } from '../thresholds.js';

const HISTORY_DAYS = 30;
const MAX_CHARTED = 24;

export async function render(root, params = {}) {
  const summary = h('div', { class: 'summary', role: 'status' });
  const tableBox = h('div');
  const editBox = h('div', { id: 'satellite-editor' });
  const newSatellite = h('details', { class: 'card', id: 'new-satellite' }, h('summary', {}, h('h2', { class: 'inline' }, 'New satellite')));
  const newFormation = h('details', { class: 'card', id: 'new-formation' }, h('summary', {}, h('h2', { class: 'inline' }, 'New formation')));
  root.append(
    section(
      'Satellites',
      h('p', { class: 'hint' }, `Tracking older than ${STALE_TEXT} is marked stale (plans refuse it unless accepted). ${DECAY_RATE.label}: ${DECAY_RATE.definition}, as the server computes it. Attitude: the mode commanded now by the command plan on board; `, h('a', { href: href('week') }, 'the week view'), ' shows every satellite’s commands over the current and next command window. A satellite’s name opens its page: its drag-factor estimates, and Estimate now.'),
      summary,
      tableBox
    ),
    editBox,
    newSatellite,
    newFormation
  );
  const chartBox = h('div', { class: 'chart-box' });
  const chartSection = section(`Mean altitude, last ${HISTORY_DAYS} days of tracking`, chartBox);
  root.append(chartSection);

  let rows;
  let formations = [];
  let satellites = [];
  const load = async () => {
    [rows, formations, satellites] = await Promise.all([api('/api/v1/fleet'), api('/api/v1/formations').catch(() => []), api('/api/v1/satellites')]);
  };
  try {
    await load();
  } catch (e) {
    tableBox.append(errorBox(e, 'The fleet could not be loaded'));
    chartSection.remove();
    return;
  }
  newSatellite.append(satelliteForm({ onSaved: () => refresh() }));
  const showFormationForm = () => {
    newFormation.querySelector('form, .note')?.remove();
    if (satellites.length < 2) {
      newFormation.append(h('p', { class: 'note' }, `A formation needs a chief and at least one member: create ${plural(2 - satellites.length, 'more satellite')} first.`));
      return;
    }
    newFormation.append(
      formationForm({
        satellites,
        fleet: rows,
        onSaved: (f) => {
          location.hash = href('formation', { id: f.id });
        },
      })
    );
  };
  const showTable = () => {
    const roles = new Map();
    for (const f of formations) {
      const add = (id, role) => {
        if (!roles.has(id)) roles.set(id, []);
        roles.get(id).push({ f, role });
      };
      add(f.chief_id, 'chief');
      for (const m of f.members) add(m.satellite_id, 'member');
    }
    const stale = rows.filter((r) => isStale(r.tracking_age_s));
    summary.textContent = `${plural(rows.length, 'satellite')}; ${stale.length} with stale or no tracking; ${plural(formations.length, 'formation')}.`;
    const columns = [
      { label: 'Satellite', cell: (r) => h('span', {}, h('a', { href: href('satellite', { id: r.satellite_id }) }, h('strong', {}, r.name)), r.norad_id ? h('span', { class: 'muted' }, ` · NORAD ${r.norad_id}`) : null) },
      {
        label: 'Formation',
        cell: (r) =>
          (roles.get(r.satellite_id) || []).map(({ f, role }, i) => [
            i ? ', ' : '',
            h('a', { href: href('formation', { id: f.id }) }, f.name),
            ` (${role})`,
          ]),
      },
      { label: 'Latest tracking (UTC)', cell: (r) => (r.latest_tracking_epoch ? utc(r.latest_tracking_epoch) : 'none') },
      {
        label: 'Tracking age',
        cell: (r) => {
          if (r.tracking_age_s === null || r.tracking_age_s === undefined) return badge('no tracking', 'bad');
          const text = duration(r.tracking_age_s);
          return isStale(r.tracking_age_s)
            ? h('span', {}, text, ' ', badge('stale', 'warn', `older than ${STALE_TEXT}`))
            : h('span', {}, text, ' ', badge('fresh', 'ok'));
        },
      },
      { label: 'Mean altitude', num: true, cell: (r) => num(r.mean_altitude_km, 2, 'km') },
      { label: DECAY_RATE.label, num: true, cell: (r) => decayRate(r.decay_rate_m_per_day) },
      {
        label: 'Attitude now',
        cell: (r) => {
          if (r.attitude === null) return h('span', { class: 'muted' }, 'no command plan on board');
          const a = r.attitude;
          return h(
            'span',
            {},
            badge(mode(a.mode), a.mode === 'HIGH_DRAG' ? 'high' : 'low'),
            a.since ? h('span', { class: 'muted' }, ` since ${utc(a.since)}`) : null,
            a.command_plan_id ? [' · ', h('a', { href: href('plan', { command_plan: a.command_plan_id }) }, `command plan #${a.command_plan_id}`)] : null
          );
        },
      },
      {
        label: 'Edit',
        cell: (r) => {
          const sat = satellites.find((x) => x.id === r.satellite_id);
          if (!sat) return '';
          const b = h('button', { type: 'button', 'aria-label': `Edit ${sat.name}` }, 'Edit');
          b.addEventListener('click', () => {
            replace(editBox, section(`Edit ${sat.name}`, satelliteForm({ satellite: sat, onSaved: () => refresh() })));
            editBox.querySelector('input')?.focus();
          });
          return b;
        },
      },
    ];
    // The satellite an alarm links to (#/fleet?satellite=ID) is marked and scrolled to.
    const selected = Number(params.satellite);
    columns.rowClass = (r) => [stale.includes(r) ? 'row-stale' : '', r.satellite_id === selected ? 'row-selected' : ''].join(' ').trim() || null;
    replace(
      tableBox,
      table(columns, rows, {
        caption: 'Satellites and their latest tracking',
        empty: 'No satellites yet: create the first with the New satellite form below, then upload its tracking on the Tracking upload page.',
      })
    );
  };
  const refresh = async () => {
    await load();
    showTable();
    showFormationForm();
  };
  showTable();
  showFormationForm();
  tableBox.querySelector('tr.row-selected')?.scrollIntoView({ block: 'center' });
  if (!rows.length) newSatellite.open = true;
  if (!formations.length && satellites.length >= 2) newFormation.open = true;

  // Altitude history of the satellites with tracking.
  const tracked = rows.filter((r) => r.latest_tracking_epoch).slice(0, MAX_CHARTED);
  if (!tracked.length) {
    chartBox.append(h('p', { class: 'empty' }, 'No tracking yet: upload element sets on the Tracking upload page.'));
    return;
  }
  try {
    const series = await Promise.all(
      tracked.map(async (r) => {
        const to = r.latest_tracking_epoch;
        const from = new Date(toSeconds(to) * 1000 - HISTORY_DAYS * 86400e3).toISOString();
        const states = await api(`/api/v1/satellites/${r.satellite_id}/states`, { query: { from } });
        return { r, x: states.map((s) => toSeconds(s.epoch)), y: states.map((s) => s.mean_elements.altitude_km) };
      })
    );
    // Satellites tracked at very different times would squash the axis: chart those within
    // HISTORY_DAYS of the most recent tracking.
    const newest = Math.max(...series.map((s) => Math.max(...s.x)));
    const shown = series.filter((s) => Math.max(...s.x) >= newest - HISTORY_DAYS * 86400);
    const joined = joinSeries(shown);
    chart(chartBox, {
      title: 'Mean altitude',
      x: joined.x,
      yLabel: 'Mean altitude',
      unit: 'km',
      digits: 3,
      series: shown.map((s, i) => ({ label: s.r.name, y: joined.ys[i], points: true })),
    });
    const left = series.length - shown.length;
    if (left) chartBox.append(h('p', { class: 'hint' }, `${plural(left, 'satellite')} whose latest tracking is more than ${HISTORY_DAYS} days older than the newest are not drawn (see their tracking age above).`));
    chartBox.append(h('p', { class: 'hint' }, `Newest tracking ${relative(new Date(newest * 1000).toISOString())}.`));
  } catch (e) {
    chartBox.append(errorBox(e, 'The altitude history could not be loaded'));
  }
}
