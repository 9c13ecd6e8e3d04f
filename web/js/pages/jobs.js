// Jobs: recent runs (re-plans, command plans) and their outcomes, and the next scheduled runs.

import { api } from '../api.js';
import { badge, busy, errorBox, field, flash, h, replace, section, table } from '../dom.js';
import { duration, relative, toSeconds, utc } from '../format.js';
import { href, setParams } from '../routes.js';
import { guard, requireRole } from '../session.js';

const STATE_KIND = { queued: 'neutral', running: 'warn', succeeded: 'ok', failed: 'bad' };

export async function render(root, params) {
  const formations = await api('/api/v1/formations').catch(() => []);
  const fname = new Map(formations.map((f) => [f.id, f.name]));
  const select = h(
    'select',
    { id: 'jobs-formation', name: 'formation' },
    h('option', { value: '' }, 'All formations'),
    formations.map((f) => h('option', { value: String(f.id), selected: String(f.id) === params.formation_id }, `${f.name} (#${f.id})`))
  );
  const limit = h(
    'select',
    { id: 'jobs-limit', name: 'limit' },
    ['20', '50', '100', '200'].map((n) => h('option', { value: n, selected: n === (params.limit || '50') }, n))
  );
  const refreshButton = h('button', { type: 'button' }, 'Refresh');
  const recent = h('div', { 'aria-live': 'polite' });
  const next = h('div');
  const queueStatus = h('div', { 'aria-live': 'polite', id: 'queue-status' });
  const queueFormation = h(
    'select',
    { id: 'queue-formation', name: 'queue-formation' },
    formations.map((f) => h('option', { value: String(f.id), selected: String(f.id) === params.formation_id }, `${f.name} (#${f.id})`))
  );
  const queue = (kind, label) => {
    const b = guard(h('button', { type: 'button', disabled: !formations.length }, label), 'queueing a job', 'operator');
    b.addEventListener('click', () =>
      busy(b, async () => {
        try {
          requireRole('queueing a job', 'operator');
          const job = await api('/api/v1/jobs', { method: 'POST', json: { formation_id: Number(queueFormation.value), kind } });
          flash(queueStatus, `Job #${job.id} (${kind === 'replan' ? 're-plan' : 'command plan'}) queued for ${fname.get(job.formation_id) || `formation #${job.formation_id}`}; the scheduler picks it up at its next tick.`);
          await load();
        } catch (e) {
          replace(queueStatus, errorBox(e, 'Nothing was queued'));
        }
      })
    );
    return b;
  };
  root.append(
    section('Next scheduled runs', next),
    section(
      'Run now',
      h('p', { class: 'hint' }, 'Queue a job outside the schedule (recorded as manual, with the name you signed in as).'),
      h('div', { class: 'row' }, field('Formation', queueFormation), queue('replan', 'Queue a re-plan now'), queue('command_plan', 'Queue a command plan now')),
      queueStatus
    ),
    section('Recent runs', h('div', { class: 'row picker' }, field('Formation', select), field('Show', limit), refreshButton), recent)
  );

  // The schedule comes with each formation.
  if (!formations.length) {
    next.append(h('p', { class: 'empty' }, 'No formations, so nothing is scheduled.'));
  } else {
    next.append(
      table(
        [
          { label: 'Formation', cell: (f) => h('a', { href: href('formation', { id: f.id }) }, f.name) },
          { label: 'Next re-plan (UTC)', cell: (f) => (f.schedule.next_replan ? `${utc(f.schedule.next_replan)} (${relative(f.schedule.next_replan)})` : '—') },
          { label: 'Re-plan cadence', cell: (f) => `every ${f.replan_every_hours} h at ${f.replan_at_utc} UTC` },
          { label: 'Next command plan (UTC)', cell: (f) => (f.schedule.next_command_plan ? `${utc(f.schedule.next_command_plan)} (${relative(f.schedule.next_command_plan)})` : '—') },
          {
            label: 'Command plan cadence',
            cell: (f) => `${weekday(f.command_plan_weekday)} at ${f.command_plan_at_utc} UTC, ${f.command_plan_days} days`,
          },
        ],
        formations,
        { caption: 'When the scheduler runs next' }
      )
    );
  }

  let timer = null;
  const load = async () => {
    clearTimeout(timer);
    setParams({ formation_id: select.value, limit: limit.value });
    let jobs;
    try {
      jobs = await api('/api/v1/jobs', { query: { formation_id: select.value, limit: limit.value } });
    } catch (e) {
      replace(recent, errorBox(e, 'The jobs could not be loaded'));
      return;
    }
    const failed = jobs.filter((j) => j.state === 'failed').length;
    replace(
      recent,
      h('p', { class: 'summary', role: 'status' }, `${jobs.length} run${jobs.length === 1 ? '' : 's'} shown; ${failed} failed.`),
      table(
        [
          { label: 'Job', cell: (j) => `#${j.id}` },
          { label: 'Formation', cell: (j) => h('a', { href: href('formation', { id: j.formation_id }) }, fname.get(j.formation_id) || `#${j.formation_id}`) },
          { label: 'Kind', cell: (j) => (j.kind === 'replan' ? 'Re-plan' : j.kind === 'command_plan' ? 'Command plan' : j.kind) },
          { label: 'Slot (UTC)', cell: (j) => utc(j.slot) },
          { label: 'Reason', cell: (j) => j.reason || '—' },
          { label: 'Run after (UTC)', cell: (j) => utc(j.run_after) },
          { label: 'State', cell: (j) => badge(j.state, STATE_KIND[j.state] || 'neutral') },
          { label: 'Attempts', num: true, cell: (j) => `${j.attempts} of ${j.max_attempts}` },
          { label: 'Created (UTC)', cell: (j) => utc(j.created_at) },
          { label: 'Ran', cell: (j) => (j.started_at ? `${utc(j.started_at)}${j.finished_at ? `, ${duration(toSeconds(j.finished_at) - toSeconds(j.started_at))}` : ', running'}` : 'not started') },
          {
            label: 'Outcome',
            cell: (j) => {
              if (j.error) return h('span', { class: 'bad-text' }, j.error);
              const links = [];
              if (j.plan_id) links.push(h('a', { href: href('plan', { formation: j.formation_id, plan: j.plan_id }) }, `plan #${j.plan_id}`));
              if (j.command_plan_id) links.push(h('a', { href: href('plan', { formation: j.formation_id, command_plan: j.command_plan_id }) }, `command plan #${j.command_plan_id}`));
              return links.length ? links.flatMap((l, i) => (i ? [', ', l] : [l])) : '—';
            },
          },
        ],
        jobs,
        { caption: 'Recent scheduler runs, newest first', empty: 'No runs recorded yet.' }
      )
    );
    // While something is queued or running, look again every few seconds (until the page is left).
    if (jobs.some((j) => j.state === 'queued' || j.state === 'running')) {
      recent.append(h('p', { class: 'hint' }, 'Jobs are pending: this list refreshes every 3 s.'));
      timer = setTimeout(() => {
        if (recent.isConnected) load();
      }, 3000);
    } else {
      timer = null;
    }
  };
  select.addEventListener('change', load);
  limit.addEventListener('change', load);
  refreshButton.addEventListener('click', () => busy(refreshButton, load));
  await load();
}

function weekday(d) {
  if (typeof d === 'string') return d.charAt(0).toUpperCase() + d.slice(1);
  // Numbers: ISO 1 = Monday … 7 = Sunday (0 read as Sunday too).
  const names = ['Sunday', 'Monday', 'Tuesday', 'Wednesday', 'Thursday', 'Friday', 'Saturday', 'Sunday'];
  return names[d] ?? String(d);
}
