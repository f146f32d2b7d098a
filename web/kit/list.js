// The entries of a setting's text as typed ("1,0,sqrt(2)/2"): only where
// they are cut; what each means is the core's (its parsers).

// An error whose message is already in the reader's language (the page's
// own, not the core's, which lib/messages.js translates).
export const ownError = (message) => Object.assign(new Error(message), { own: true });

// The entries of "a,b,c" as typed; commas inside parentheses or brackets
// (atan2(1, 2)) do not split. With n: exactly n non-empty entries, or an
// ownError(message).
export function splitList(text, n, message) {
  const parts = [];
  let depth = 0;
  let start = 0;
  const s = String(text);
  for (let i = 0; i < s.length; i++) {
    if (s[i] === '(' || s[i] === '[') depth += 1;
    else if (s[i] === ')' || s[i] === ']') depth -= 1;
    else if (s[i] === ',' && depth === 0) {
      parts.push(s.slice(start, i).trim());
      start = i + 1;
    }
  }
  parts.push(s.slice(start).trim());
  if (n !== undefined && (parts.length !== n || parts.some((p) => p === ''))) throw ownError(message);
  return parts;
}

// A setting's text for field texts: as typed, joined by commas.
export const joinList = (texts) => texts.map((x) => String(x).trim()).join(',');
