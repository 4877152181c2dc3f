// node-mavlink as a MAVLink ground station (or any third-party tool) on a UDP
// socket, for the live interop tests: it sends what node-mavlink encodes
// (signed with node-mavlink's signer where asked), keeps every byte in both
// directions, decodes what arrives with node-mavlink as it arrives, and
// resolves expectations on the frames. Also the messages it sends and the
// comparison of a capture with interop_frame_dump's reading of it.
'use strict';

const dgram = require('dgram');
const fs = require('fs');
const path = require('path');
const frames = require('./frames');
const { runOk } = require('./harness');

const { mav } = frames;

// Colour-learning state ids (statemachine/color_learning/color_learning_machine.hpp,
// append-only so HEARTBEAT.custom_mode keeps its meaning).
const STATE_PAUSED = 16;
const STATE_ABORTED = 19;
// proto/wire/commands.hpp.
const CMD_PAUSE_RESUME = 31011;
const CMD_ABORT = 31012;
const CMD_SAVE_MAP = 31014;
const MAV_RESULT_ACCEPTED = 0;
const MAV_RESULT_DENIED = 2;
const MAV_PARAM_TYPE_INT32 = 6;
const MAV_PARAM_TYPE_REAL32 = 9;
const MAV_STATE_ACTIVE = 4;
const MAV_TYPE_GCS = 6;
const STEP_TIMEOUT_MS = 8000;

// A UDP socket on 127.0.0.1 (port 0: any free port).
function bindUdp(port = 0) {
  const socket = dgram.createSocket('udp4');
  return new Promise((resolve, reject) => {
    socket.once('error', reject);
    socket.bind(port, '127.0.0.1', () => resolve(socket));
  });
}

class GroundStation {
  // `sysid`/`compid`: who node-mavlink says it is; `linkId`: its signing link.
  constructor(socket, key, { sysid = 255, compid = 190, linkId = 1 } = {}) {
    this.socket = socket;
    this.key = key;
    this.sysid = sysid;
    this.compid = compid;
    this.linkId = linkId;
    this.peer = null;
    this.rx = [];  // datagrams received, in order
    this.tx = [];  // frames sent that our parser must accept
    this.seq = 0;
    this.lastSignMs = 0;
    this.waiters = [];
    this.tlog = [];  // the frames node-mavlink found, as .tlog records (receive time)
    this.decoder = new frames.LiveDecoder(key, (packet, rec) => {
      const stamp = Buffer.alloc(8);
      stamp.writeBigUInt64BE(BigInt(Date.now()) * 1000n, 0);
      this.tlog.push(stamp, packet.buffer);
      this.onRecord(rec);
    });
    socket.on('message', (msg, rinfo) => {
      if (this.peer === null) this.peer = rinfo;
      this.rx.push(Buffer.from(msg));
      this.decoder.feed(msg);
    });
  }

  onRecord(rec) {
    for (const w of [...this.waiters]) {
      if (w.pred(rec)) {
        this.waiters.splice(this.waiters.indexOf(w), 1);
        clearTimeout(w.timer);
        w.resolve(rec);
      }
    }
  }

  // Registers now (before the request goes out, so no answer is missed) and
  // resolves with the first frame from here on that `pred` accepts.
  expect(what, pred, timeoutMs = STEP_TIMEOUT_MS) {
    return new Promise((resolve, reject) => {
      const w = { pred, resolve, reject, what };
      w.timer = setTimeout(() => {
        this.waiters.splice(this.waiters.indexOf(w), 1);
        reject(new Error(`timed out after ${timeoutMs} ms waiting for ${what}`));
      }, timeoutMs);
      this.waiters.push(w);
    });
  }

  // Resolves once `cond()` holds: now, or after some frame arrives.
  until(what, cond, timeoutMs = STEP_TIMEOUT_MS) {
    if (cond()) return Promise.resolve();
    return this.expect(what, () => cond(), timeoutMs);
  }

  abandon(reason) {
    for (const w of this.waiters.splice(0)) {
      clearTimeout(w.timer);
      w.reject(new Error(`${reason} while waiting for ${w.what}`));
    }
  }

  // node-mavlink's encoder (MavLinkProtocolV2.serialize), and its signer
  // (sign) for `signWith` a key. A signer must not repeat a timestamp on a
  // stream, and node-mavlink's is in whole milliseconds: each frame gets the
  // clock or one more than the last, whichever is later.
  encode(message, signWith = null) {
    const flags = signWith ? mav.MavLinkProtocolV2.IFLAG_SIGNED : 0;
    const protocol = new mav.MavLinkProtocolV2(this.sysid, this.compid, flags);
    const bytes = protocol.serialize(message, this.seq);
    this.seq = (this.seq + 1) & 255;
    if (!signWith) return bytes;
    this.lastSignMs = Math.max(Date.now(), this.lastSignMs + 1);
    return protocol.sign(bytes, this.linkId, signWith, this.lastSignMs);
  }

  send(message, { signed = false, key = null, ours = true } = {}) {
    if (this.peer === null) throw new Error('no peer yet: nothing has been received');
    const bytes = this.encode(message, signed ? (key || this.key) : null);
    if (ours) this.tx.push(bytes);
    this.socket.send(bytes, this.peer.port, this.peer.address);
  }
}

function heartbeat() {
  const m = new mav.minimal.Heartbeat();
  m.type = MAV_TYPE_GCS;
  m.autopilot = 8;  // MAV_AUTOPILOT_INVALID
  m.baseMode = 0;
  m.customMode = 0;
  m.systemStatus = MAV_STATE_ACTIVE;
  m.mavlinkVersion = 3;
  return m;
}

function addressed(m, target) {
  m.targetSystem = target.sysid;
  m.targetComponent = target.compid;
  return m;
}

function paramSet(target, id, value, type) {
  const m = addressed(new mav.common.ParamSet(), target);
  m.paramId = id;
  m.paramValue = value;
  m.paramType = type;
  return m;
}

function paramRead(target, id, index) {
  const m = addressed(new mav.common.ParamRequestRead(), target);
  m.paramId = id;
  m.paramIndex = index;
  return m;
}

function command(target, cmd, param1 = 0) {
  const m = addressed(new mav.common.CommandLong(), target);
  m.command = cmd;
  m.confirmation = 0;
  m._param1 = param1;
  return m;
}

// MAV_PARAM_TYPE_INT32 travels bytewise in the float (docs/telemetry.md).
function int32AsFloat(v) {
  const b = Buffer.alloc(4);
  b.writeInt32LE(v, 0);
  return b.readFloatLE(0);
}

const isValue = (id, bits) => (r) =>
  r.name === 'PARAM_VALUE' && r.fields.param_id === id && (bits === undefined || r.fields.param_value === bits);
const isAck = (cmd) => (r) => r.name === 'COMMAND_ACK' && r.fields.command === cmd;
// A vehicle's HEARTBEAT (not a ground station's).
const isHeartbeat = (pred) => (r) => r.name === 'HEARTBEAT' && r.fields.type !== MAV_TYPE_GCS && pred(r.fields);

// Sends PARAM_REQUEST_LIST to `target` and resolves with every PARAM_VALUE
// (a Map name -> fields) once all param_count of them came back. One
// collector from before the request: several PARAM_VALUEs may arrive in one
// datagram, handed over in one go.
async function requestAllParams(gs, target) {
  const seen = new Map();
  let count = 0;
  const all = gs.expect('every PARAM_VALUE after PARAM_REQUEST_LIST', (r) => {
    if (r.name !== 'PARAM_VALUE' || r.sysid !== target.sysid) return false;
    count = r.fields.param_count;
    seen.set(r.fields.param_index, r.fields);
    return count > 0 && seen.size >= count;
  });
  gs.send(addressed(new mav.common.ParamRequestList(), target));
  await all;
  return new Map([...seen.values()].map((v) => [v.param_id, v]));
}

// Our parser (interop_frame_dump) against node-mavlink's records of the same
// bytes: counts, signatures and the frame-by-frame disagreements.
async function compareCapture(label, bytes, nodeRecords, args, keyFile, work) {
  const file = path.join(work, `${label}.raw`);
  fs.writeFileSync(file, bytes);
  const dump = await runOk(`dump-${label}`, args.dump, ['--key-file', keyFile, file], work, 60000);
  const ours = frames.parseDump(dump.stdout, `interop_frame_dump ${file}`);
  frames.checkTheCheckBites(ours.records);
  const diffs = frames.compareRecords(ours.records, nodeRecords);
  const signed = nodeRecords.filter((r) => r.signed);
  const result = {
    label,
    ours: ours.records.length,
    theirs: nodeRecords.length,
    signed: signed.length,
    nodeBadSignatures: signed.filter((r) => !r.sig_ok).length,
    oursUnverified: ours.records.filter((r) => r.signed && !r.sig_ok).length,
    disagreements: frames.disagreements(diffs),
    diffs,
    summary: ours.summary,
    byName: frames.countBy(nodeRecords, 'name'),
  };
  console.log(`${label}: frames ours ${result.ours}, node-mavlink ${result.theirs}, signed ` +
              `${result.signed} (bad signatures: node-mavlink ${result.nodeBadSignatures}, ours ` +
              `${result.oursUnverified}), disagreements ${result.disagreements}`);
  console.log(`${label}: by message ${JSON.stringify(result.byName)}; ours ${JSON.stringify(ours.summary)}`);
  return result;
}

// What compareCapture found wrong, as sentences (none: all is well).
function captureProblems(r) {
  const problems = [];
  if (r.ours === 0) problems.push(`${r.label}: our parser found no frame`);
  if (r.ours !== r.theirs) problems.push(`${r.label}: frame counts differ`);
  if (r.disagreements > 0) problems.push(`${r.label}: ${r.disagreements} frame(s) disagree:\n${frames.describeDiffs(r.diffs)}`);
  if (r.nodeBadSignatures > 0 || r.oursUnverified > 0) problems.push(`${r.label}: bad signatures`);
  if (r.signed === 0) problems.push(`${r.label}: no signed frame to check`);
  if (r.summary.crc_errors > 0 || r.summary.signature_failures > 0) {
    problems.push(`${r.label}: our parser refused frames: ${JSON.stringify(r.summary)}`);
  }
  return problems;
}

// Every packet node-mavlink finds in `buffers` (concatenated), in order.
function splitPackets(buffers) {
  return new Promise((resolve) => {
    const packets = [];
    const splitter = new mav.MavLinkPacketSplitter();
    const parser = splitter.pipe(new mav.MavLinkPacketParser());
    parser.on('data', (p) => packets.push(p));
    parser.on('end', () => resolve(packets));
    splitter.end(Buffer.concat(buffers));
  });
}

// node-mavlink's own reading of the bytes it encoded.
async function decodeOwn(buffers, key) {
  return (await splitPackets(buffers)).map((p) => frames.packetRecord(p, key));
}

module.exports = {
  STATE_PAUSED,
  STATE_ABORTED,
  CMD_PAUSE_RESUME,
  CMD_ABORT,
  CMD_SAVE_MAP,
  MAV_RESULT_ACCEPTED,
  MAV_RESULT_DENIED,
  MAV_PARAM_TYPE_INT32,
  MAV_PARAM_TYPE_REAL32,
  MAV_STATE_ACTIVE,
  MAV_TYPE_GCS,
  STEP_TIMEOUT_MS,
  bindUdp,
  GroundStation,
  heartbeat,
  addressed,
  paramSet,
  paramRead,
  command,
  int32AsFloat,
  isValue,
  isAck,
  isHeartbeat,
  requestAllParams,
  compareCapture,
  captureProblems,
  splitPackets,
  decodeOwn,
};
