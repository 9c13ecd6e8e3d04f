// The dragfleet HTTP API: fetch with RFC 9457 problems turned into ApiError (title, detail,
// field). The browser sends the session cookie itself (same origin); a 401 means the session is
// gone: api() says so with a 'dragfleet:unauthenticated' event (session.js signs the page out).

import { noteServiceTime } from './format.js';

export class ApiError extends Error {
  constructor(status, problem, path) {
    const title = problem.title || (status ? `HTTP ${status}` : 'Request failed');
    super(problem.detail ? `${title}: ${problem.detail}` : title);
    this.status = status;
    this.title = title;
    this.detail = problem.detail || '';
    this.field = problem.field || null;
    this.type = problem.type || null;
    this.path = path;
    /** The whole problem body (some carry more, such as an ingest report). */
    this.problem = problem;
  }
}

/**
 * Call the API. options: method, json (body as JSON), body + contentType (raw), query (object),
 * raw (return the Response), signingIn (a 401 is the sign-in's own answer, not a lost session).
 */
export async function api(path, options = {}) {
  const { method = 'GET', json, body, contentType, query, raw = false, signingIn = false } = options;
  let url = path;
  if (query) {
    const q = new URLSearchParams();
    for (const [k, v] of Object.entries(query)) if (v !== undefined && v !== null && v !== '') q.set(k, v);
    const s = q.toString();
    if (s) url += (url.includes('?') ? '&' : '?') + s;
  }
  const headers = { Accept: 'application/json, application/problem+json' };
  let payload = body;
  if (json !== undefined) {
    headers['Content-Type'] = 'application/json';
    payload = JSON.stringify(json);
  } else if (contentType) {
    headers['Content-Type'] = contentType;
  }
  let resp;
  try {
    resp = await fetch(url, { method, headers, body: payload, credentials: 'same-origin' });
  } catch (e) {
    throw new ApiError(0, {
      title: 'Server unreachable',
      detail: `The dashboard could not reach the dragfleet server (${e.message}). Check that it is running and reload the page.`,
    }, path);
  }
  const serviceTime = resp.headers.get('dragfleet-service-time');
  if (serviceTime) noteServiceTime(serviceTime);
  if (!resp.ok) {
    let problem = {};
    const ct = resp.headers.get('content-type') || '';
    try {
      if (ct.includes('json')) problem = await resp.json();
      else problem = { detail: (await resp.text()).slice(0, 500) };
    } catch {
      problem = {};
    }
    if (resp.status === 503 && resp.headers.get('retry-after')) {
      problem.detail = `${problem.detail || 'The server is busy.'} Try again in ${resp.headers.get('retry-after')} s.`;
    }
    if (resp.status === 401 && !signingIn) {
      window.dispatchEvent(new CustomEvent('dragfleet:unauthenticated', { detail: { path } }));
    }
    throw new ApiError(resp.status, problem, path);
  }
  if (raw) return resp;
  if (resp.status === 204) return null;
  const ct = resp.headers.get('content-type') || '';
  return ct.includes('json') ? resp.json() : resp.text();
}
