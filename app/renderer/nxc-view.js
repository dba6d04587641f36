'use strict';
// The NXC tab: the program as NXC source for the brick (read only), from nxc/generate.js.
const { generateNxc } = require('../../nxc/generate');

function createNxcView({ pre, profile }) {
  return {
    show(ast) {
      try {
        pre.textContent = generateNxc(ast, profile());
      } catch (err) {
        if (!err.userFacing) throw err;
        pre.textContent = `// ${err.message}`;
      }
    },
  };
}

module.exports = { createNxcView };
