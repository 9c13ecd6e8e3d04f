// Who the dashboard is signed in as: the server's answer to GET /api/v1/session, cached. Signing
// in and out, the role checks of write actions (buttons disabled with the role they need), and
// the 'dragfleet:operator' event pages listen to (plan.js: the author of a command plan cannot
// approve it). A 401 from any call (api.js) signs the page out.

import { ApiError, api } from './api.js';

/** The roles, lowest first: each may do what the ones before it may. */
export const ROLES = ['viewer', 'operator', 'approver', 'admin'];

let current = null;
const listeners = [];

/** The signed-in account ({id, name, role, via}), or null when signed out. */
export function session() {
  return current;
}

/** Call fn(session, previous) whenever the session changes. */
export function onSessionChange(fn) {
  listeners.push(fn);
}

function set(next) {
  const previous = current;
  current = next;
  for (const fn of listeners) fn(current, previous);
  window.dispatchEvent(new CustomEvent('dragfleet:operator', { detail: { name: current ? current.name : '', role: current ? current.role : null } }));
}

/** Whether the signed-in account has at least `role`. */
export function hasRole(role) {
  return !!current && ROLES.indexOf(current.role) >= ROLES.indexOf(role);
}

/** Whether the signed-in account is `name` (account names compare case-insensitively). */
export function isSignedInAs(name) {
  return !!current && !!name && current.name.toLowerCase() === String(name).toLowerCase();
}

/** Why the signed-in account may not do `action` ("approving a command plan"), or null when it may. */
export function roleProblem(action, role) {
  if (!current) return `Sign in before ${action}.`;
  if (hasRole(role)) return null;
  return `Signed in as ${current.name} (${current.role}): ${action} needs the ${role} role.`;
}

/** Thrown before a write action the signed-in account's role does not allow. Returns its name. */
export function requireRole(action, role) {
  const problem = roleProblem(action, role);
  if (problem) throw new ApiError(0, { title: current ? `The ${role} role is needed` : 'Not signed in', detail: problem });
  return current.name;
}

/**
 * Disable a write action's button when the role is below `role`, with a title saying so (it
 * never enables a button something else disabled). Returns the button.
 */
export function guard(button, action, role) {
  const problem = roleProblem(action, role);
  if (problem) {
    button.disabled = true;
    button.title = problem;
    button.dataset.needsRole = role;
  }
  return button;
}

/** Ask the server who this browser is signed in as (null: nobody). */
export async function loadSession() {
  let who = null;
  try {
    who = await api('/api/v1/session');
  } catch (e) {
    if (e.status !== 401) throw e;
  }
  set(who);
  return who;
}

/** Sign in with a name and password (an ApiError with status 401 when either is wrong). */
export async function signIn(name, password) {
  const s = await api('/api/v1/session', { method: 'POST', json: { name, password }, signingIn: true });
  set({ id: s.account.id, name: s.account.name, role: s.account.role, via: 'session' });
  return current;
}

/** Sign out (the session ends on the server; signed out here whatever it answers). */
export async function signOut() {
  try {
    await api('/api/v1/session', { method: 'DELETE' });
  } finally {
    if (current) set(null);
  }
}

// A 401 from any call: the session expired or was ended elsewhere.
window.addEventListener('dragfleet:unauthenticated', () => {
  if (current) set(null);
});
