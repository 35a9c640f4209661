/**
 * How the replay's times read: the recording's wall-clock time in the viewer's local time zone
 * (date, hh:mm:ss and the zone's offset), spans as m:ss.s, the speed as 0.25x..4x. Plain
 * functions of numbers, shared by the page's timeline and the headset's panel.
 */

const pad = (n: number, width = 2): string => String(n).padStart(width, '0');

/** A wall-clock instant [s since 1970, UTC] in local time: "2025-03-14 09:26:53". */
export function localDateTime(unixS: number): string {
  if (!Number.isFinite(unixS)) return '—';
  const d = new Date(Math.floor(unixS) * 1000);
  return `${d.getFullYear()}-${pad(d.getMonth() + 1)}-${pad(d.getDate())} ${pad(d.getHours())}:${pad(d.getMinutes())}:${pad(d.getSeconds())}`;
}

/** The local time zone's offset from UTC at that instant: "UTC+01:00", "UTC". */
export function utcOffset(unixS: number): string {
  const minutes = -new Date(Math.floor(unixS) * 1000).getTimezoneOffset();
  if (!Number.isFinite(minutes) || minutes === 0) return 'UTC';
  const sign = minutes > 0 ? '+' : '-';
  const m = Math.abs(minutes);
  return `UTC${sign}${pad(Math.floor(m / 60))}:${pad(m % 60)}`;
}

/** A span [s] as m:ss.s ("1:05.3"), h:mm:ss.s from an hour on; negative spans read as 0. */
export function span(seconds: number): string {
  const tenths = Math.round(Math.max(0, Number.isFinite(seconds) ? seconds : 0) * 10);
  const h = Math.floor(tenths / 36000);
  const m = Math.floor((tenths % 36000) / 600);
  const s = (tenths % 600) / 10;
  const ss = s.toFixed(1).padStart(4, '0');
  return h > 0 ? `${h}:${pad(m)}:${ss}` : `${m}:${ss}`;
}

/** A playback speed: "0.25x", "1x", "4x". */
export function speedLabel(speed: number): string {
  return `${Number(speed.toFixed(2))}x`;
}
