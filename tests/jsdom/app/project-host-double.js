'use strict';
// Test double of the host API's project and autosave methods (docs/ide.md "The host API").

/** A host API double over an in-memory folder, with the real conflict rule. */
function fakeHost() {
  const files = new Map();
  let autosave = null;
  const hashOf = (text) => `h${text.length}-${[...text].reduce((a, c) => (a * 31 + c.charCodeAt(0)) >>> 0, 7)}`.padEnd(40, '0').slice(0, 40);
  const calls = [];
  return {
    files,
    calls,
    get autosave() { return autosave; },
    async call(method, params) {
      calls.push(method);
      switch (method) {
        case 'projects.write': {
          const current = files.get(params.name);
          if (current !== undefined && !params.overwrite && hashOf(current) !== params.baseHash) {
            throw Object.assign(new Error('conflict'), { code: 'conflict' });
          }
          files.set(params.name, params.text);
          return { name: params.name, hash: hashOf(params.text) };
        }
        case 'projects.read': return { name: params.name, text: files.get(params.name), hash: hashOf(files.get(params.name)) };
        case 'autosave.save': autosave = params.text; return { saved: true };
        case 'autosave.load': return { text: autosave };
        default: throw new Error(`unexpected ${method}`);
      }
    },
  };
}

module.exports = { fakeHost };
