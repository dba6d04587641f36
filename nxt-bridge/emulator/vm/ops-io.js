'use strict';
// The IO-map opcodes (c_cmd.c cCmdIOGetSet, cCmdExecuteSetOut): read and write the fields of the
// Input and Output modules through io-map.js. SETOUT takes one port or an array of ports and
// several (field, value) pairs; ports past C are skipped, as the firmware skips them.
const { Type, Op, Status } = require('./constants');

function fieldValue(ds, id) {
  return ds.type(id) === Type.FLOAT ? Math.trunc(ds.getFloat(id)) : ds.getInt(id) | 0;
}

function storeField(ds, dest, value) {
  if (ds.type(dest) === Type.FLOAT) ds.setFloat(dest, 0, value);
  else ds.setInt(dest, 0, value >>> 0);
}

function portsOf(ds, id) {
  if (ds.type(id) !== Type.ARRAY) return [ds.getInt(id)];
  const dv = ds.dopeVectorOf(id);
  return Array.from({ length: dv.count }, (_, i) => ds.getInt(id + 1, ds.elementOffset(dv, i)));
}

const handlers = {
  [Op.SETIN](vm, ins) {
    const [src, portId, field] = ins.args;
    vm.io.setInput(vm.ds.getInt(portId), field, fieldValue(vm.ds, src));
    return Status.NO_ERR;
  },
  [Op.GETIN](vm, ins) {
    const [dest, portId, field] = ins.args;
    storeField(vm.ds, dest, vm.io.getInput(vm.ds.getInt(portId), field));
    return Status.NO_ERR;
  },
  [Op.GETOUT](vm, ins) {
    const [dest, portId, field] = ins.args;
    storeField(vm.ds, dest, vm.io.getOutput(vm.ds.getInt(portId), field));
    return Status.NO_ERR;
  },
  [Op.SETOUT](vm, ins) {
    const [, portArg, ...pairs] = ins.args;
    const fields = [];
    for (let i = 0; i + 1 < pairs.length; i += 2) fields.push([pairs[i], fieldValue(vm.ds, pairs[i + 1])]);
    for (const port of portsOf(vm.ds, portArg)) vm.io.setOutput(port, fields);
    return Status.NO_ERR;
  },
};

module.exports = { handlers };
