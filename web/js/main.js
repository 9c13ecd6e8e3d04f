// The dashboard shell: shows the page of the hash route (routes.js), the operator's name, errors in
// words instead of a blank page. It imports the pages; nothing imports it.

import { api, operator, operatorProblem, setOperator } from './api.js';
import { disposeCharts } from './charts.js';
import { errorBox, h, replace } from './dom.js';
import { ROUTES, currentRoute } from './routes.js';

/** Each page's module, loaded when first shown (the only place that imports pages). */
const PAGES = {
  fleet: () => import('./pages/fleet.js'),
  week: () => import('./pages/week.js'),
  formation: () => import('./pages/formation.js'),
  plan: () => import('./pages/plan.js'),
  tracking: () => import('./pages/tracking.js'),
  jobs: () => import('./pages/jobs.js'),
  feasibility: () => import('./pages/feasibility.js'),
};

const main = document.getElementById('main');
const banner = document.getElementById('banner');
let generation = 0;

function showBanner(err) {
  replace(banner, errorBox(err, 'Unexpected error'), h('button', { type: 'button', onclick: () => (banner.hidden = true) }, 'Dismiss'));
  banner.hidden = false;
}

async function render() {
  const gen = ++generation;
  const { page, params } = currentRoute();
  const title = ROUTES[page];
  document.title = `${title} · dragfleet`;
  for (const a of document.querySelectorAll('nav a[data-page]')) {
    if (a.dataset.page === page) a.setAttribute('aria-current', 'page');
    else a.removeAttribute('aria-current');
  }
  disposeCharts();
  const heading = h('h1', { tabindex: '-1' }, title);
  const body = h('div', { class: 'page-body' }, h('p', { class: 'loading', role: 'status' }, 'Loading…'));
  replace(main, heading, body);
  main.dataset.page = page;
  main.dataset.ready = 'false';
  try {
    const mod = await PAGES[page]();
    if (gen !== generation) return;
    replace(body);
    await mod.render(body, params, { heading });
  } catch (e) {
    if (gen !== generation) return;
    console.warn('page failed', e);
    body.append(
      errorBox(e, `The ${title} page could not be shown`),
      h('button', { type: 'button', onclick: () => render() }, 'Try again')
    );
  } finally {
    if (gen === generation) main.dataset.ready = 'true';
  }
}

function setupOperator() {
  const input = document.getElementById('operator');
  input.value = operator();
  const save = () => {
    setOperator(input.value);
    const note = document.getElementById('operator-note');
    const name = input.value.trim();
    const problem = operatorProblem(name);
    if (problem) input.setAttribute('aria-invalid', 'true');
    else input.removeAttribute('aria-invalid');
    note.textContent = problem || (name ? `Write actions are recorded as “${name}”.` : 'Enter your name to approve and export.');
    // Pages that enable buttons by who is acting (approve: not the creator) listen for this.
    window.dispatchEvent(new CustomEvent('dragfleet:operator', { detail: { name } }));
  };
  input.addEventListener('input', save);
  input.addEventListener('change', save);
  save();
}

async function serverStatus() {
  const el = document.getElementById('server-status');
  try {
    const r = await api('/readyz');
    el.textContent = `server ${r.status} (${r.database})`;
  } catch (e) {
    el.textContent = `server not ready: ${e.title || e.message}`;
  }
}

window.addEventListener('error', (e) => showBanner(e.error || { title: 'Script error', detail: e.message }));
window.addEventListener('unhandledrejection', (e) => showBanner(e.reason || { title: 'Unhandled error' }));
window.addEventListener('hashchange', () => {
  if (location.hash.startsWith('#/') || location.hash === '') {
    render().then(() => main.querySelector('h1')?.focus());
  }
});
document.querySelector('.skip')?.addEventListener('click', (e) => {
  e.preventDefault();
  main.focus();
});

setupOperator();
serverStatus();
render();
