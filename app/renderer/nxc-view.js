'use strict';
// The NXC tab: the program as NXC source for the brick (read only), from nxc/generate.js, with
// "Save .nxc" (the text shown) and "Save .rxe" (compiled by nbc on the host: host method nxc.compile).
const { generateNxc } = require('../../nxc/generate');
const { print } = require('../../lang');

/**
 * @param {{pre: HTMLElement, profile: () => object, host?: {call: Function}, t?: Function,
 *   save?: (blob: Blob, fileName: string) => void, setting?: () => {title: string, steps: number, profile: object},
 *   toast?: (message: string, isError: boolean) => void}} deps
 */
function createNxcView({ pre, profile, host, t, save, setting, toast }) {
  let shown = null; // the AST whose NXC is shown, when it has one

  const stem = () => (setting().title || 'program').replace(/[^\p{L}\p{N}_-]+/gu, '_').slice(0, 40) || 'program';

  return {
    show(ast) {
      try {
        pre.textContent = generateNxc(ast, profile());
        shown = ast;
      } catch (err) {
        if (!err.userFacing) throw err;
        pre.textContent = `// ${err.message}`;
        shown = null;
      }
    },
    saveNxc() {
      if (!shown) return toast(t('nxcNothing'), true);
      return save(new Blob([pre.textContent], { type: 'text/plain' }), `${stem()}.nxc`);
    },
    async saveRxe() {
      if (!shown) return toast(t('nxcNothing'), true);
      const { steps, profile: overrides } = setting();
      try {
        const { base64 } = await host.call('nxc.compile', { program: print(shown), steps, profile: JSON.stringify(overrides || {}) });
        const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
        return save(new Blob([bytes], { type: 'application/octet-stream' }), `${stem()}.rxe`);
      } catch (err) {
        return toast(err.code === 'nbc-missing' ? t('nxcNeedNbc') : t('nxcCompileFailed', { message: err.message }), true);
      }
    },
  };
}

module.exports = { createNxcView };
