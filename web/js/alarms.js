// The alarm banner at the top of every page while signed in, as Yamcs and COSMOS show theirs: the
// active alarms of GET /api/v1/alarms (the conditions of the Prometheus rule file, judged by the
// server from the stored state). Unacknowledged ones are listed, critical first, each with its
// message, a link to its satellite or formation and an Acknowledge button (operators and up) that
// asks for an optional comment; acknowledged ones are collapsed to a count that opens. Polled
// every 30 s, and again after an acknowledgement or a page change. Only the shell imports it.

import { api } from './api.js';
import { badge, errorBox, h, replace } from './dom.js';
import { plural, relative, toSeconds, utc } from './format.js';
import { href } from './routes.js';
import { guard } from './session.js';

/** How often the banner asks the server again [ms]. */
const POLL_MS = 30000;

let box = null;
let timer = null;
/** The latest answer, or the error that replaced it. */
let latest = null;
let failure = null;
/** Critical alarms already shown: a critical one seen for the first time is announced (role alert). */
const announced = new Set();
/** The alarm whose acknowledgement form is open: polls do not redraw under the operator's typing. */
let asking = null;
/** Whether the acknowledged ones are shown (kept across redraws). */
let expanded = false;
/** A request in flight: a second refresh waits for it instead of racing it. */
let inFlight = null;
/** The answer drawn last: the same answer is not drawn twice (an alert is an alert once). */
let drawn = null;

/** Show the banner in `element` and keep it current (again: just refresh). */
export function startAlarms(element) {
  box = element;
  box.hidden = false;
  if (!timer) timer = setInterval(() => refreshAlarms(), POLL_MS);
  return refreshAlarms();
}

/** Signed out: no banner, no polling, nothing remembered. */
export function stopAlarms() {
  if (timer) clearInterval(timer);
  timer = null;
  latest = null;
  failure = null;
  drawn = null;
  asking = null;
  expanded = false;
  announced.clear();
  if (box) {
    replace(box);
    box.hidden = true;
  }
}

/** Ask the server for the active alarms now and redraw (unless a comment is being typed). */
export async function refreshAlarms() {
  if (!box || !timer) return;
  if (!inFlight) {
    inFlight = api('/api/v1/alarms')
      .then((list) => {
        latest = list;
        failure = null;
      })
      .catch((e) => {
        // Signed out meanwhile: the shell stops the banner.
        if (e.status !== 401) failure = e;
      })
      .finally(() => {
        inFlight = null;
      });
  }
  await inFlight;
  if (!asking && timer && drawn !== (failure || latest)) draw();
}

/** "CUBE-D" linked to its satellite (on the fleet page) or formation. */
function subjectLink(a) {
  const s = a.subject;
  const target = s.kind === 'satellite' ? href('fleet', { satellite: s.id }) : href('formation', { id: s.id });
  return h('a', { href: target, class: 'alarm-subject' }, s.name);
}

function severityBadge(a) {
  return badge(a.severity, a.severity === 'critical' ? 'bad' : 'warn');
}

/** What a row says of its alarm: severity, subject, message and since when. */
function alarmText(a) {
  return [severityBadge(a), ' ', subjectLink(a), ' ', h('span', { class: 'alarm-message' }, a.message), ' ', sinceText(a)];
}

function sinceText(a) {
  // Ages on the service clock (a demo's simulated one too), as the list was judged.
  const now = latest && latest.generated_at ? toSeconds(latest.generated_at) : undefined;
  return h('span', { class: 'alarm-since muted' }, `since ${utc(a.since)} (${relative(a.since, now)})`);
}

/** The acknowledgement form of one alarm, in its row: an optional comment, then the POST. */
function askComment(a, row, button) {
  asking = a.key;
  button.hidden = true;
  const input = h('input', { id: `alarm-comment-${a.key.replace(/[^a-z0-9]+/gi, '-')}`, maxlength: '500', autocomplete: 'off', spellcheck: 'true' });
  const status = h('div', { class: 'alarm-ack-status' });
  const confirm = h('button', { type: 'submit', class: 'primary' }, 'Confirm acknowledgement');
  const cancel = h('button', { type: 'button' }, 'Cancel');
  const form = h(
    'form',
    { class: 'alarm-ack', 'aria-label': `Acknowledge the alarm about ${a.subject.name}` },
    h('label', { for: input.id }, 'Comment (optional)'),
    input,
    confirm,
    cancel,
    status
  );
  const close = () => {
    asking = null;
    draw();
  };
  cancel.addEventListener('click', () => {
    close();
    box.querySelector(`[data-key="${CSS.escape(a.key)}"] button`)?.focus();
  });
  form.addEventListener('keydown', (e) => {
    if (e.key === 'Escape') cancel.click();
  });
  form.addEventListener('submit', async (e) => {
    e.preventDefault();
    confirm.disabled = true;
    replace(status);
    try {
      const comment = input.value.trim();
      await api(`/api/v1/alarms/${encodeURIComponent(a.key)}/acknowledge`, { method: 'POST', json: comment ? { comment } : {} });
      asking = null;
      await refreshAlarms();
      box.querySelector('.alarms-head')?.focus();
    } catch (err) {
      confirm.disabled = false;
      // Cleared meanwhile (404) or acknowledged by someone else (409): the list is stale, say so.
      replace(status, errorBox(err, 'Not acknowledged'));
      input.focus();
    }
  });
  row.append(form);
  input.focus();
}

function unacknowledgedRow(a) {
  const fresh = a.severity === 'critical' && !announced.has(a.key);
  const button = guard(
    h('button', { type: 'button', class: 'alarm-ack-button', 'aria-label': `Acknowledge ${a.subject.name}: ${a.message}` }, 'Acknowledge'),
    'acknowledging an alarm',
    'operator'
  );
  const row = h(
    'li',
    { class: `alarm alarm-${a.severity}`, 'data-key': a.key, role: fresh ? 'alert' : null },
    ...alarmText(a),
    ' ',
    button
  );
  button.addEventListener('click', () => askComment(a, row, button));
  return row;
}

function acknowledgedRow(a) {
  const ack = a.acknowledged;
  return h(
    'li',
    { class: `alarm alarm-acknowledged alarm-${a.severity}`, 'data-key': a.key },
    ...alarmText(a),
    h('span', { class: 'alarm-ack-by' }, `Acknowledged by ${ack.by} at ${utc(ack.at)}`, ack.comment ? `: “${ack.comment}”` : '.')
  );
}

function draw() {
  if (!box) return;
  drawn = failure || latest;
  if (failure && !latest) {
    box.className = 'alarms alarms-warning';
    replace(box, h('p', { class: 'alarms-head', tabindex: '-1' }, `The alarms could not be read: ${failure.title}${failure.detail ? ` (${failure.detail})` : ''}. Retrying every ${POLL_MS / 1000} s.`));
    return;
  }
  if (!latest) return;
  const open = latest.alarms.filter((a) => !a.acknowledged);
  const acknowledged = latest.alarms.filter((a) => a.acknowledged);
  const critical = open.filter((a) => a.severity === 'critical').length;
  const warning = open.length - critical;
  if (!latest.alarms.length) {
    box.className = 'alarms alarms-clear';
    replace(box, h('p', { class: 'alarms-head', tabindex: '-1' }, 'No active alarms.'));
    announced.clear();
    return;
  }
  box.className = `alarms ${critical ? 'alarms-critical' : warning ? 'alarms-warning' : 'alarms-quiet'}`;
  const counts = [critical ? `${critical} critical` : null, warning ? `${warning} warning` : null].filter(Boolean).join(', ');
  const head = h(
    'p',
    { class: 'alarms-head', tabindex: '-1' },
    h('strong', {}, open.length ? `${plural(open.length, 'active alarm')}: ${counts}` : 'Every active alarm is acknowledged'),
    failure ? h('span', { class: 'muted' }, ` (not updated: ${failure.title})`) : null
  );
  const details = acknowledged.length
    ? h(
        'details',
        { class: 'alarms-acknowledged', open: expanded },
        h('summary', {}, `${acknowledged.length} acknowledged`),
        h('ul', { class: 'alarm-list' }, acknowledged.map(acknowledgedRow))
      )
    : null;
  details?.addEventListener('toggle', () => {
    expanded = details.open;
  });
  replace(box, head, open.length ? h('ul', { class: 'alarm-list', 'aria-label': 'Unacknowledged alarms' }, open.map(unacknowledgedRow)) : null, details);
  // Announced once: later redraws of the same critical alarm are not alerts again.
  for (const a of open) if (a.severity === 'critical') announced.add(a.key);
  for (const key of [...announced]) if (!open.some((a) => a.key === key)) announced.delete(key);
}
