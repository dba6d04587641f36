'use strict';
// Control flow and clump scheduling opcodes (c_cmd.c cCmdInterpUnop1/Unop2/Binop): jumps and
// branches (offsets in code words from the instruction), subroutine calls as clump hand-overs, clump
// endings that fire dependents, mutexes, waits that rest a clump until a tick, the tick and stop.
const { Type, Op, Status, NOT_A_DS_ID, NOT_A_CLUMP } = require('./constants');
const { compareWords } = require('./values');
const { VmFault } = require('./dataspace');

const signedWord = (w) => (w << 16) >> 16;

function branchIf(vm, ins, taken) {
  if (taken) vm.pcDelta = signedWord(ins.args[0]);
  return Status.NO_ERR;
}

const handlers = {
  [Op.JMP](vm, ins) {
    return branchIf(vm, ins, true);
  },
  // Both operands are read as words: the firmware's branch compare rounds a float (cCmdGetVal).
  [Op.BRCMP](vm, ins) {
    const { ds } = vm;
    const [, a, b] = ins.args;
    return branchIf(vm, ins, compareWords(ins.cc, ds.getInt(a), ds.getInt(b), ds.type(a), ds.type(b)));
  },
  [Op.BRTST](vm, ins) {
    const id = ins.args[1];
    const v = id === NOT_A_DS_ID ? 0 : vm.ds.getInt(id) | 0;
    return branchIf(vm, ins, compareWords(ins.cc, v, 0, Type.SLONG, Type.SLONG)); // tested as a signed long
  },
  [Op.STOP](vm, ins) {
    const id = ins.args[0];
    if (id === NOT_A_DS_ID || vm.ds.getInt(id) > 0) return Status.STOP_REQ;
    return Status.NO_ERR;
  },
  [Op.FINCLUMP](vm, ins) {
    const clump = vm.sched.current;
    vm.sched.remove(clump);
    const [begin, end] = ins.args.map(signedWord);
    if (begin !== -1 || end !== -1) {
      for (let i = begin; i <= end; i++) vm.sched.fire(vm.clumps[clump].dependents[i]);
    }
    return Status.CLUMP_DONE;
  },
  [Op.FINCLUMPIMMED](vm, ins) {
    vm.sched.remove(vm.sched.current);
    vm.sched.fire(ins.args[0]);
    return Status.CLUMP_DONE;
  },
  [Op.SUBCALL](vm, ins) {
    const [subroutine, callerVar] = ins.args;
    if (!vm.clumps[subroutine]) throw new VmFault(Status.ERR_INSTR, `subroutine call to clump ${subroutine}, which does not exist`);
    const caller = vm.sched.current;
    vm.ds.setInt(callerVar, 0, caller);
    vm.sched.remove(caller);
    vm.sched.run(subroutine);
    return Status.CLUMP_SUSPEND;
  },
  [Op.SUBRET](vm, ins) {
    const caller = vm.ds.getInt(ins.args[0]) & 0xff;
    if (caller === NOT_A_CLUMP || !vm.clumps[caller]) throw new VmFault(Status.ERR_INSTR, `subroutine return to clump ${caller}, which does not exist`);
    vm.sched.remove(vm.sched.current);
    vm.sched.run(caller);
    return Status.CLUMP_DONE;
  },
  [Op.ACQUIRE](vm, ins) {
    const mutex = vm.mutex(ins.args[0]);
    const clump = vm.sched.current;
    if (mutex.owner === NOT_A_CLUMP) {
      mutex.owner = clump;
      return Status.NO_ERR;
    }
    vm.sched.remove(clump);
    mutex.waiting.push(clump);
    return Status.CLUMP_SUSPEND;
  },
  [Op.RELEASE](vm, ins) {
    const mutex = vm.mutex(ins.args[0]);
    mutex.owner = mutex.waiting.length ? mutex.waiting.shift() : NOT_A_CLUMP;
    if (mutex.owner !== NOT_A_CLUMP) vm.sched.run(mutex.owner);
    return Status.NO_ERR;
  },
  // wait 0 gives the other clumps a turn; otherwise the clump rests until tick + ms.
  [Op.WAIT](vm, ins) {
    const [dest, msId] = ins.args;
    const ms = msId === NOT_A_DS_ID ? 0 : vm.ds.getInt(msId);
    let status = Status.ROTATE_QUEUE;
    if (ms !== 0) {
      vm.sched.rest(vm.sched.current, vm.tick + ms);
      status = Status.CLUMP_SUSPEND;
    }
    if (dest !== NOT_A_DS_ID) vm.ds.setInt(dest, 0, vm.timer());
    return status;
  },
  [Op.GETTICK](vm, ins) {
    vm.ds.setInt(ins.args[0], 0, vm.timer());
    return Status.NO_ERR;
  },
};

module.exports = { handlers };
