// Week view: every satellite's commanded attitude (HIGH/LOW drag) over the current and the next
// command window, from GET /api/v1/fleet/commands: the command plan on board and the approved one
// waiting for uplink, the attitude now and the next switch.

import { api } from '../api.js';
import { chart, joinSeries } from '../charts.js';
import { badge, errorBox, h, section, table } from '../dom.js';
import { mode, plural, relative, toSeconds, utc } from '../format.js';
import { href } from '../routes.js';

/** A window's state in words, and its badge kind. */
export const WINDOW_STATE = {
  on_board: ['on board', 'high'],
  approved: ['approved, waiting for uplink', 'ok'],
  outdated: ['outdated', 'warn'],
};

/** The on-board window that starts after `nowS`, if any. */
function onBoardLater(s, nowS) {
  return s.windows.find((w) => w.state === 'on_board' && toSeconds(w.start) > nowS) || null;
}

export async function render(root) {
  let week;
  try {
    week = await api('/api/v1/fleet/commands');
  } catch (e) {
    root.append(errorBox(e, 'The week’s commands could not be loaded'));
    return;
  }
  const now = toSeconds(week.now);
  const from = toSeconds(week.from);
  const to = toSeconds(week.to);
  const commanded = week.satellites.filter((s) => s.windows.length);
  root.append(
    h(
      'p',
      { class: 'summary', role: 'status', id: 'week-summary' },
      `${utc(week.from)} → ${utc(week.to)}: ${plural(commanded.length, 'satellite')} of ${week.satellites.length} with commands on board or approved. Now: ${utc(week.now)}.`
    )
  );

  const stateBadge = (w) => {
    const [text, kind] = WINDOW_STATE[w.state] || [w.state, 'neutral'];
    return badge(text, kind, w.outdated_because || undefined);
  };
  const windowCell = (s, wanted) => {
    const ws = s.windows.filter((w) => wanted.includes(w.state));
    if (!ws.length) return h('span', { class: 'muted' }, 'none');
    return ws.map((w) =>
      h(
        'div',
        { class: 'window', dataset: { commandPlan: String(w.command_plan_id), state: w.state } },
        h('a', { href: href('plan', { formation: s.formation_id, command_plan: w.command_plan_id }) }, `#${w.command_plan_id}`),
        ' ',
        stateBadge(w),
        h('br'),
        h('span', { class: 'muted' }, `${utc(w.start)} → ${utc(w.end)}`),
        w.outdated_because ? h('div', { class: 'hint-warn' }, `Outdated: ${w.outdated_because}`) : null
      )
    );
  };
  root.append(
    section(
      'Attitude now and the next switch',
      table(
        [
          { label: 'Satellite', cell: (s) => h('strong', {}, s.name) },
          { label: 'Formation', cell: (s) => (s.formation_id ? h('a', { href: href('formation', { id: s.formation_id }) }, s.formation) : h('span', { class: 'muted' }, 'none')) },
          {
            label: 'Attitude now',
            cell: (s) =>
              s.attitude_now
                ? h('span', { class: 'attitude-now' }, badge(mode(s.attitude_now.mode), s.attitude_now.mode === 'HIGH_DRAG' ? 'high' : 'low'), h('span', { class: 'muted' }, ` since ${utc(s.attitude_now.since)}`))
                : s.default_attitude
                  ? h(
                      'span',
                      { class: 'attitude-now' },
                      badge(mode(s.default_attitude), 'neutral', 'no command plan on board covers now'),
                      h('span', { class: 'muted' }, onBoardLater(s, now) ? ` (formation default until #${onBoardLater(s, now).command_plan_id} starts ${utc(onBoardLater(s, now).start)})` : ' (formation default, nothing on board)')
                    )
                  : h('span', { class: 'muted' }, 'not in a formation'),
          },
          {
            label: 'Next switch',
            cell: (s) =>
              s.next_switch
                ? h(
                    'span',
                    { class: 'next-switch', dataset: { time: s.next_switch.time } },
                    `to ${mode(s.next_switch.mode)} at `,
                    h('time', { datetime: s.next_switch.time }, utc(s.next_switch.time)),
                    ` (${relative(s.next_switch.time, now)})`
                  )
                : h('span', { class: 'muted' }, 'none commanded'),
          },
          { label: 'On board', cell: (s) => windowCell(s, ['on_board']) },
          { label: 'Approved, waiting for uplink', cell: (s) => windowCell(s, ['approved', 'outdated']) },
          { label: 'Commands on board run out', cell: (s) => (s.on_board_until ? `${utc(s.on_board_until)} (${relative(s.on_board_until, now)})` : h('span', { class: 'muted' }, s.windows.some((w) => w.state === 'on_board') ? 'after this view' : '—')) },
        ],
        week.satellites,
        { caption: 'Every satellite, by id', empty: 'No satellites yet: create them on the Fleet page.' }
      )
    )
  );

  const charts = section('Commanded attitude, HIGH and LOW drag');
  root.append(charts);
  charts.append(
    h('p', { class: 'hint' }, 'Per satellite: the command plan on board (lower lane) and the approved one waiting for uplink (upper lane). The dashed line is now. The charts zoom together; drag across one to zoom.')
  );
  if (!commanded.length) {
    charts.append(h('p', { class: 'empty' }, 'No command plan is on board or approved: approve and export one on the Plan page.'));
    return;
  }
  for (const s of commanded) {
    const box = h('div', { class: 'chart-box timeline', dataset: { satellite: String(s.satellite_id) } });
    charts.append(box);
    // Lanes: on board at 0 (LOW) / 1 (HIGH), the waiting plan 1.6 / 2.6.
    const lanes = s.windows.map((w) => (w.state === 'on_board' ? 0 : 1.6));
    const parts = s.windows.map((w, i) => {
      const x = [];
      const y = [];
      for (const sp of w.spans) {
        x.push(toSeconds(sp.start));
        y.push(lanes[i] + (sp.mode === 'HIGH_DRAG' ? 1 : 0));
      }
      if (w.spans.length) {
        const last = w.spans[w.spans.length - 1];
        x.push(toSeconds(last.end));
        y.push(y[y.length - 1]);
      }
      return { x, y };
    });
    const j = joinSeries(parts);
    const ticks = [];
    s.windows.forEach((w, i) => {
      ticks.push([lanes[i], `LOW #${w.command_plan_id}`], [lanes[i] + 1, `HIGH #${w.command_plan_id}`]);
    });
    const highCount = s.windows.map((w) => w.spans.filter((sp) => sp.mode === 'HIGH_DRAG').length);
    chart(box, {
      title: `${s.name}${s.formation ? ` (${s.formation})` : ''}: ${s.windows.map((w, i) => `#${w.command_plan_id} ${(WINDOW_STATE[w.state] || [w.state])[0]}, ${plural(highCount[i], 'HIGH-drag window')}`).join('; ')}`,
      x: j.x,
      xRange: [from, to],
      yLabel: 'Attitude',
      height: 190,
      group: 'week',
      yRange: [-0.3, Math.max(...lanes) + 1.3],
      yTicks: ticks,
      markers: [{ x: now, label: 'now' }],
      series: s.windows.map((w, i) => ({
        label: `#${w.command_plan_id} ${(WINDOW_STATE[w.state] || [w.state])[0]}`,
        y: j.ys[i],
        stepped: true,
        color: w.state === 'on_board' ? '#c2271f' : w.state === 'approved' ? '#25822f' : '#9a5b00',
        width: 1.5,
        valueText: (v) => (v - lanes[i] >= 0.5 ? 'HIGH drag' : 'LOW drag'),
        uplot: { fill: w.state === 'on_board' ? 'rgba(194, 39, 31, 0.18)' : 'rgba(37, 130, 47, 0.18)', fillTo: lanes[i] },
      })),
    });
  }
}
