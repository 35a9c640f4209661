/**
 * The page's URL parameters, checked before anything joins: every parameter is either valid or
 * a {@link ParamProblem} that says what is wrong and what would be valid; the page shows the
 * problems and does not connect (it never joins silently as something else). The session name
 * is checked against the server's list (GET /api/sessions) separately, by {@link checkSession},
 * since that needs the server.
 *
 * Parameters: session (default: the server's first), role (operator | spectator | admin;
 * default operator), token (the role's token), name (1 to 32 characters; default a generated
 * one), ws (a ws:// or wss:// URL; default this page's server), align (tx,ty,tz,yawDeg,scale),
 * antialias (0 | 1), bench (VOXELS,DRONES: the benchmark's synthetic scene, no server).
 */
import { parseAlignment, identityAlignment, type Alignment } from './scene/alignment';
import { Role } from './protocol/wire';

/** One parameter that cannot be used as given. */
export interface ParamProblem {
  /** The parameter's name ("role"). */
  param: string;
  /** What is wrong, quoting the value ("role "pilot" is not a role"). */
  text: string;
  /** What would be valid ("operator, spectator or admin"). */
  valid: string;
  /** Values to offer as links (the valid roles, the server's sessions); empty: none. */
  suggestions: string[];
}

/** The role names of the URL, as the protocol's roles. */
export const ROLES: Readonly<Record<string, Role>> = { operator: Role.Operator, spectator: Role.Spectator, admin: Role.Admin };

const ROLES_VALID = 'operator (take control and move the team), spectator (watch only) or admin (an operator who may force a takeover and command the autopilots)';
/** The server refuses strings over 256 bytes (docs/PROTOCOL.md) and keeps 32 characters of a name. */
const MAX_STRING_BYTES = 256;
const MAX_NAME_CHARS = 32;
const KNOWN = ['session', 'role', 'token', 'name', 'ws', 'align', 'antialias', 'bench'];

export interface PageParams {
  /** The session to join; null: the server's first (GET /api/sessions). */
  session: string | null;
  role: Role;
  /** The role as the URL names it ("operator" when not given). */
  roleName: string;
  token: string;
  name: string;
  /** The WebSocket URL of the server. */
  wsUrl: string;
  /** True when `ws` names a server: its session list is not this page's to fetch. */
  wsGiven: boolean;
  /** T_V^I from `align`; null when not given (the immersive default places the team). */
  alignment: Alignment | null;
  antialias: boolean;
  /** The benchmark's synthetic scene: [voxels, drones]; null: a real session. */
  bench: [number, number] | null;
}

const utf8Bytes = (s: string): number => new TextEncoder().encode(s).length;
// C0, DEL, C1, bidirectional marks/overrides/isolates and zero-width characters: the server
// strips them from names (docs/PROTOCOL.md, "Display names").
const HIDDEN_CHARS = /[\u0000-\u001f\u007f-\u009f\u200b-\u200f\u202a-\u202e\u2060-\u2069\ufeff]/u;

const problem = (param: string, text: string, valid: string, suggestions: string[] = []): ParamProblem => ({ param, text, valid, suggestions });

/**
 * Reads the parameters of `search` (location.search) for a page at `page` (its protocol and
 * host give the default WebSocket URL). Returns the parameters (defaults where a value was
 * refused) and every problem found; the page joins only when there are none.
 */
export function parsePageParams(search: string, page: { protocol: string; host: string }): { params: PageParams; problems: ParamProblem[] } {
  const query = new URLSearchParams(search);
  const problems: ParamProblem[] = [];
  const seen = new Set<string>();
  for (const key of query.keys()) {
    if (seen.has(key)) continue;
    seen.add(key);
    if (!KNOWN.includes(key)) problems.push(problem(key, `"${key}" is not a parameter of this page`, `the parameters are ${KNOWN.join(', ')}`));
    else if (query.getAll(key).length > 1) problems.push(problem(key, `${key} is given ${query.getAll(key).length} times`, `give it once`));
  }
  const get = (key: string): string | null => query.get(key);

  let session: string | null = null;
  const sessionText = get('session');
  if (sessionText !== null) {
    if (sessionText.trim() === '') problems.push(problem('session', 'session is empty', 'a session name, or leave it out to join the server\'s first session'));
    else if (utf8Bytes(sessionText) > MAX_STRING_BYTES) problems.push(problem('session', `session is ${utf8Bytes(sessionText)} bytes long`, `a session name of at most ${MAX_STRING_BYTES} bytes`));
    else session = sessionText;
  }

  const roleText = get('role');
  let roleName = 'operator';
  if (roleText !== null) {
    if (Object.hasOwn(ROLES, roleText)) roleName = roleText;
    else problems.push(problem('role', roleText === '' ? 'role is empty' : `role "${roleText}" is not a role`, ROLES_VALID, Object.keys(ROLES)));
  }

  const token = get('token') ?? '';
  if (utf8Bytes(token) > MAX_STRING_BYTES) problems.push(problem('token', `token is ${utf8Bytes(token)} bytes long`, `the role's token, at most ${MAX_STRING_BYTES} bytes`));

  let name = `${roleName}-${Math.floor(Math.random() * 1000)}`;
  const nameText = get('name');
  if (nameText !== null) {
    const trimmed = nameText.trim();
    const chars = [...trimmed].length;
    if (trimmed === '') problems.push(problem('name', 'name is empty', `1 to ${MAX_NAME_CHARS} characters, or leave it out for a generated one`));
    else if (chars > MAX_NAME_CHARS) problems.push(problem('name', `name is ${chars} characters long`, `1 to ${MAX_NAME_CHARS} characters`));
    else if (HIDDEN_CHARS.test(trimmed)) problems.push(problem('name', 'name holds control or invisible characters', `1 to ${MAX_NAME_CHARS} visible characters`));
    else name = trimmed;
  }

  const defaultWs = `${page.protocol === 'https:' ? 'wss' : 'ws'}://${page.host}/ws`;
  let wsUrl = defaultWs;
  const wsText = get('ws');
  if (wsText !== null) {
    const wsValid = 'a WebSocket URL such as ws://127.0.0.1:8080/ws (wss:// when the page is https), or leave it out for this page\'s server';
    let url: URL | null = null;
    try {
      url = new URL(wsText);
    } catch {
      problems.push(problem('ws', `ws "${wsText}" is not a URL`, wsValid));
    }
    if (url && url.protocol !== 'ws:' && url.protocol !== 'wss:') problems.push(problem('ws', `ws "${wsText}" is not a ws:// or wss:// URL`, wsValid));
    else if (url && page.protocol === 'https:' && url.protocol === 'ws:')
      problems.push(problem('ws', `ws "${wsText}" is unencrypted, and this page is https: the browser refuses it`, 'a wss:// URL'));
    else if (url) wsUrl = url.href;
  }

  const alignText = get('align');
  let alignment: Alignment | null = null;
  if (alignText !== null) {
    const alignValid = 'tx,ty,tz,yawDeg,scale: 5 numbers, metres and degrees in the headset\'s frame, scale in (0, 100] (e.g. 0,0,-1.5,0,0.3)';
    const parsed = parseAlignment(alignText, identityAlignment());
    if (alignText === '') problems.push(problem('align', 'align is empty', alignValid));
    else if (parsed.error) problems.push(problem('align', parsed.error, alignValid));
    else alignment = parsed.alignment;
  }

  const antialiasText = get('antialias');
  if (antialiasText !== null && antialiasText !== '0' && antialiasText !== '1')
    problems.push(problem('antialias', `antialias "${antialiasText}" is neither 0 nor 1`, '0 (off, for software rendering) or 1 (on, the default)', ['0', '1']));

  let bench: [number, number] | null = null;
  const benchText = get('bench');
  if (benchText !== null) {
    const parts = benchText === '' ? [] : benchText.split(',');
    const counts = parts.map((p) => (/^\d+$/.test(p.trim()) ? Number(p) : NaN));
    if (parts.length > 2 || counts.some((c) => !Number.isFinite(c)))
      problems.push(problem('bench', `bench "${benchText}" is not VOXELS,DRONES`, 'two whole numbers, e.g. 50000,10 (either may be left out)'));
    else bench = [counts[0] ?? 50000, counts[1] ?? 10];
  }

  return {
    params: { session, role: ROLES[roleName], roleName, token, name, wsUrl, wsGiven: wsText !== null, alignment, antialias: antialiasText !== '0', bench },
    problems,
  };
}

/** The session named in the URL against the server's list: a problem when it is not there. */
export function checkSession(session: string, sessions: readonly string[]): ParamProblem | null {
  if (sessions.includes(session)) return null;
  return problem(
    'session',
    `no session named "${session}"`,
    sessions.length === 0 ? 'this server has no session' : `a session of this server: ${sessions.join(', ')}`,
    [...sessions],
  );
}

/** This page's URL with `param` set to `value` (or removed when null): for the problems' links. */
export function withParam(href: string, param: string, value: string | null): string {
  const url = new URL(href);
  if (value === null) url.searchParams.delete(param);
  else url.searchParams.set(param, value);
  return url.href;
}
