'use strict';
// The web host's per-start secret, as Jupyter does it: the address `npm run web` prints carries
// `?token=...`; the first page load with it gets an HttpOnly, SameSite=Strict cookie, so the
// page's own requests and its WebSocket carry the secret without it showing in links. A local
// process that only knows the port (and can forge an Origin) gets nothing.
const crypto = require('crypto');

function createStartToken(port, token = crypto.randomBytes(24).toString('base64url')) {
  // Cookies are not kept apart by port: the name is, so two hosts on one machine do not clash.
  const cookieName = `evobot-token-${port}`;
  const expected = Buffer.from(token);
  const same = (candidate) => typeof candidate === 'string' && candidate.length === token.length
    && crypto.timingSafeEqual(Buffer.from(candidate), expected);

  const fromQuery = (req) => new URL(req.url, 'http://host.invalid').searchParams.get('token');
  const fromCookie = (req) => {
    for (const part of String(req.headers.cookie || '').split(';')) {
      const eq = part.indexOf('=');
      if (eq > 0 && part.slice(0, eq).trim() === cookieName) return part.slice(eq + 1).trim();
    }
    return null;
  };

  return {
    token,
    /** Whether the request carries this start's secret (its query or its cookie). */
    carries: (req) => same(fromQuery(req)) || same(fromCookie(req)),
    /** The Set-Cookie header for a request that came with the secret in its query, else null. */
    cookieFor: (req) => (same(fromQuery(req)) ? `${cookieName}=${token}; HttpOnly; SameSite=Strict; Path=/` : null),
  };
}

module.exports = { createStartToken };
