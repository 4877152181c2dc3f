#!/usr/bin/env node
// node-mavlink as the ground station of a live run (issue 29, item 1).
//
// The firmware (`autochroma run --realtime`, signing with --key-file)
// streams to a UDP port on 127.0.0.1 that this script listens on. Every
// datagram goes through node-mavlink's splitter and parser as it arrives.
// node-mavlink also encodes what a ground station sends back, and the
// firmware must act on it:
//   HEARTBEAT, PARAM_REQUEST_LIST  -> every PARAM_VALUE comes back (signed)
//   signed PARAM_SET (REAL32, and INT32 bytewise) -> the new value echoed,
//                                     read back, and saved in params.txt
//   unsigned PARAM_SET             -> refused: the old value echoed
//   unsigned COMMAND_LONG          -> ACK DENIED
//   COMMAND_LONG signed with another key -> dropped (counted by the firmware)
//   signed COMMAND_LONG pause, resume, save map, abort -> ACK ACCEPTED, and
//                                     HEARTBEAT.custom_mode Paused, not
//                                     Paused, colormap.bin written, Aborted
//                                     and the run ends by itself
// Afterwards interop_frame_dump decodes the bytes received and the bytes
// sent with our parser, and both must equal node-mavlink's frame by frame.
//
//   node live_udp_test.js --firmware autochroma --dump interop_frame_dump
//        --world worlds/lab.textproto --work DIR
'use strict';

const dgram = require('dgram');
const fs = require('fs');
const path = require('path');
const frames = require('./lib/frames');
const { fail, parseArgs, freshDir, writeKey, Child, runOk } = require('./lib/harness');

const { mav } = frames;
const GCS_SYSID = 255;
const GCS_COMPID = 190;  // MAV_COMP_ID_MISSIONPLANNER
const LINK_ID = 1;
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
const STEP_TIMEOUT_MS = 8000;

// The ground-station end: sends what node-mavlink encodes, keeps every byte
// in both directions, and resolves expectations as frames arrive.
class GroundStation {
  constructor(socket, key) {
    this.socket = socket;
    this.key = key;
    this.peer = null;
    this.rx = [];  // datagrams from the firmware, in order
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
    const protocol = new mav.MavLinkProtocolV2(GCS_SYSID, GCS_COMPID, flags);
    const bytes = protocol.serialize(message, this.seq);
    this.seq = (this.seq + 1) & 255;
    if (!signWith) return bytes;
    this.lastSignMs = Math.max(Date.now(), this.lastSignMs + 1);
    return protocol.sign(bytes, LINK_ID, signWith, this.lastSignMs);
  }

  send(message, { signed = false, key = null, ours = true } = {}) {
    if (this.peer === null) throw new Error('no peer yet: the firmware has sent nothing');
    const bytes = this.encode(message, signed ? (key || this.key) : null);
    if (ours) this.tx.push(bytes);
    this.socket.send(bytes, this.peer.port, this.peer.address);
  }
}

function heartbeat() {
  const m = new mav.minimal.Heartbeat();
  m.type = 6;  // MAV_TYPE_GCS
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
const isHeartbeat = (pred) => (r) => r.name === 'HEARTBEAT' && r.sysid !== GCS_SYSID && pred(r.fields);

async function conversation(gs, out) {
  const first = await gs.expect('a HEARTBEAT from the firmware', isHeartbeat(() => true), 60000);
  const target = { sysid: first.sysid, compid: first.compid };
  const steps = [];
  const step = (text) => { steps.push(text); console.log(`ok: ${text}`); };

  gs.send(heartbeat());
  // One collector from before the request: several PARAM_VALUEs may arrive
  // in one datagram, handed over in one go.
  const seen = new Map();
  let count = 0;
  const all = gs.expect('every PARAM_VALUE after PARAM_REQUEST_LIST', (r) => {
    if (r.name !== 'PARAM_VALUE') return false;
    count = r.fields.param_count;
    seen.set(r.fields.param_index, r.fields);
    return count > 0 && seen.size >= count;
  });
  gs.send(addressed(new mav.common.ParamRequestList(), target));
  await all;
  const byName = new Map([...seen.values()].map((v) => [v.param_id, v]));
  for (const name of ['PLAN_W_DIST', 'FIT_TRIALS']) {
    if (!byName.has(name)) throw new Error(`no ${name} among the ${count} parameters`);
  }
  step(`PARAM_REQUEST_LIST: all ${count} PARAM_VALUEs came back`);

  const dist = frames.f32Bits(1.25);
  let echo = gs.expect('PARAM_VALUE PLAN_W_DIST = 1.25', isValue('PLAN_W_DIST', dist));
  gs.send(paramSet(target, 'PLAN_W_DIST', 1.25, MAV_PARAM_TYPE_REAL32), { signed: true });
  await echo;
  const trials = frames.f32Bits(int32AsFloat(150));
  echo = gs.expect('PARAM_VALUE FIT_TRIALS = 150 (bytewise)', isValue('FIT_TRIALS', trials));
  gs.send(paramSet(target, 'FIT_TRIALS', int32AsFloat(150), MAV_PARAM_TYPE_INT32), { signed: true });
  await echo;
  step('signed PARAM_SET PLAN_W_DIST 1.25 (REAL32) and FIT_TRIALS 150 (INT32): echoed');

  echo = gs.expect('PARAM_VALUE PLAN_W_DIST read back as 1.25', isValue('PLAN_W_DIST', dist));
  gs.send(paramRead(target, 'PLAN_W_DIST', -1));
  await echo;
  echo = gs.expect('PARAM_VALUE FIT_TRIALS read back as 150', isValue('FIT_TRIALS', trials));
  gs.send(paramRead(target, '', byName.get('FIT_TRIALS').param_index));
  await echo;
  const saved = fs.readFileSync(path.join(out, 'params.txt'), 'utf8');
  if (!/^PLAN_W_DIST\s*=\s*1\.25\s*$/m.test(saved) || !/^FIT_TRIALS\s*=\s*150\s*$/m.test(saved)) {
    throw new Error(`params.txt does not hold the values set:\n${saved}`);
  }
  step('the values changed: read back by name and by index, and saved in params.txt');

  const refusedText = gs.expect('STATUSTEXT saying the unsigned PARAM_SET was refused',
                                (r) => r.name === 'STATUSTEXT' && /not signed/.test(r.fields.text));
  echo = gs.expect('PARAM_VALUE PLAN_W_DIST still 1.25', isValue('PLAN_W_DIST'));
  gs.send(paramSet(target, 'PLAN_W_DIST', 2.0, MAV_PARAM_TYPE_REAL32));
  const kept = await echo;
  await refusedText;
  if (kept.fields.param_value !== dist) throw new Error(`unsigned PARAM_SET changed PLAN_W_DIST: ${JSON.stringify(kept)}`);
  step('unsigned PARAM_SET refused: the old value echoed');

  await gs.expect('a HEARTBEAT of a running machine', isHeartbeat((f) =>
    f.system_status === MAV_STATE_ACTIVE && f.custom_mode !== STATE_PAUSED));
  let ack = gs.expect('COMMAND_ACK for the unsigned pause', isAck(CMD_PAUSE_RESUME));
  gs.send(command(target, CMD_PAUSE_RESUME, 0));
  let a = await ack;
  if (a.fields.result !== MAV_RESULT_DENIED) throw new Error(`unsigned pause: ${JSON.stringify(a.fields)}`);
  step('unsigned COMMAND_LONG pause: ACK DENIED');

  // Signed with another key: the firmware drops it (its summary counts it);
  // the next pause ACK must be the signed one's, ACCEPTED.
  const otherKey = Buffer.alloc(32, 0x5a);
  gs.send(command(target, CMD_PAUSE_RESUME, 0), { signed: true, key: otherKey, ours: false });
  ack = gs.expect('COMMAND_ACK for the signed pause', isAck(CMD_PAUSE_RESUME));
  let hb = gs.expect('HEARTBEAT custom_mode Paused', isHeartbeat((f) => f.custom_mode === STATE_PAUSED));
  gs.send(command(target, CMD_PAUSE_RESUME, 0), { signed: true });
  a = await ack;
  if (a.fields.result !== MAV_RESULT_ACCEPTED) throw new Error(`signed pause: ${JSON.stringify(a.fields)}`);
  if (!a.signed || !a.sig_ok) throw new Error(`the ACK is not signed with our key: ${JSON.stringify(a)}`);
  await hb;
  step('signed COMMAND_LONG pause: ACK ACCEPTED (signed), the machine is Paused');

  ack = gs.expect('COMMAND_ACK for the signed resume', isAck(CMD_PAUSE_RESUME));
  hb = gs.expect('HEARTBEAT custom_mode not Paused', isHeartbeat((f) => f.custom_mode !== STATE_PAUSED));
  gs.send(command(target, CMD_PAUSE_RESUME, 1), { signed: true });
  a = await ack;
  if (a.fields.result !== MAV_RESULT_ACCEPTED) throw new Error(`signed resume: ${JSON.stringify(a.fields)}`);
  await hb;
  step('signed COMMAND_LONG resume: ACK ACCEPTED, the machine runs again');

  const map = path.join(out, 'colormap.bin');
  if (fs.existsSync(map)) throw new Error(`${map} exists before the save command`);
  ack = gs.expect('COMMAND_ACK for save map', isAck(CMD_SAVE_MAP));
  gs.send(command(target, CMD_SAVE_MAP), { signed: true });
  a = await ack;
  if (a.fields.result !== MAV_RESULT_ACCEPTED) throw new Error(`save map: ${JSON.stringify(a.fields)}`);
  if (!fs.existsSync(map)) throw new Error(`save map ACCEPTED but ${map} is not there`);
  step('signed COMMAND_LONG save map: ACK ACCEPTED, colormap.bin written');

  ack = gs.expect('COMMAND_ACK for abort', isAck(CMD_ABORT));
  hb = gs.expect('HEARTBEAT custom_mode Aborted', isHeartbeat((f) => f.custom_mode === STATE_ABORTED));
  gs.send(command(target, CMD_ABORT), { signed: true });
  a = await ack;
  if (a.fields.result !== MAV_RESULT_ACCEPTED) throw new Error(`abort: ${JSON.stringify(a.fields)}`);
  await hb;
  step('signed COMMAND_LONG abort: ACK ACCEPTED, the machine is Aborted');
  return steps;
}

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

// node-mavlink's own reading of the bytes it encoded.
function decodeOwn(buffers, key) {
  return new Promise((resolve) => {
    const records = [];
    const splitter = new mav.MavLinkPacketSplitter();
    const parser = splitter.pipe(new mav.MavLinkPacketParser());
    parser.on('data', (p) => records.push(frames.packetRecord(p, key)));
    parser.on('end', () => resolve(records));
    splitter.end(Buffer.concat(buffers));
  });
}

async function main() {
  const args = parseArgs(process.argv.slice(2), ['firmware', 'dump', 'world', 'work']);
  const work = freshDir(args.work);
  const out = path.join(work, 'out');
  const keyFile = path.join(work, 'key.bin');
  const key = writeKey(keyFile);

  const socket = dgram.createSocket('udp4');
  await new Promise((resolve, reject) => {
    socket.once('error', reject);
    socket.bind(0, '127.0.0.1', resolve);
  });
  const port = socket.address().port;
  const gs = new GroundStation(socket, key);

  const fw = new Child('firmware', args.firmware,
                       ['run', '--world', args.world, '--seed', '1', '--skip-localization',
                        '--realtime', '--max-time', '120', '--out', out,
                        '--telemetry', `udp://127.0.0.1:${port}`, '--key-file', keyFile], work);
  fw.exited.then((e) => gs.abandon(`the firmware exited (${e.code ?? e.signal})`));
  const started = Date.now();
  let steps;
  try {
    steps = await conversation(gs, out);
  } catch (e) {
    fw.kill();
    await fw.exited;
    socket.close();
    fail(`${e.message}\nfirmware stderr: ${fw.stderr.trim().slice(-600)}`);
  }
  const exit = await fw.wait(60000).catch((e) => fail(e.message));
  await gs.decoder.finish();
  socket.close();
  const wallMs = Date.now() - started;
  if (exit.code !== 0) fail(`the firmware exited with ${exit.code ?? exit.signal}: ${fw.stderr.trim()}`);
  const summary = fw.stdout.split('\n').find((l) => /commands refused unsigned/.test(l)) || '';
  console.log(`firmware: ${summary}`);
  console.log(`run: ${wallMs} ms from start to exit`);

  const rx = await compareCapture('received', Buffer.concat(gs.rx), gs.decoder.records, args, keyFile, work);
  const tx = await compareCapture('sent', Buffer.concat(gs.tx), await decodeOwn(gs.tx, key), args, keyFile, work);

  // The same frames as a .tlog with signed frames in it, read by both tlog
  // readers (the run's own .tlog has none: it signs only what answers a
  // ground station).
  const tlogFile = path.join(work, 'received.tlog');
  fs.writeFileSync(tlogFile, Buffer.concat(gs.tlog));
  const tlogDump = await runOk('dump-tlog', args.dump, ['--key-file', keyFile, tlogFile], work, 60000);
  const tlogOurs = frames.parseDump(tlogDump.stdout, `interop_frame_dump ${tlogFile}`);
  const tlogTheirs = await frames.decodeTlog(fs.readFileSync(tlogFile), key);
  const tlog = {
    label: 'received.tlog',
    ours: tlogOurs.records.length,
    theirs: tlogTheirs.records.length,
    signed: tlogTheirs.records.filter((r) => r.signed).length,
    nodeBadSignatures: tlogTheirs.records.filter((r) => r.signed && !r.sig_ok).length,
    oursUnverified: tlogOurs.records.filter((r) => r.signed && !r.sig_ok).length,
    diffs: frames.compareRecords(tlogOurs.records, tlogTheirs.records),
    summary: tlogOurs.summary,
  };
  tlog.disagreements = frames.disagreements(tlog.diffs);
  console.log(`${tlog.label}: frames ours ${tlog.ours}, node-mavlink ${tlog.theirs}, signed ` +
              `${tlog.signed}, disagreements ${tlog.disagreements}`);

  const problems = [];
  if (tlogTheirs.stats.crc_errors > 0 || tlogTheirs.stats.unknown > 0) {
    problems.push(`node-mavlink tlog: ${JSON.stringify(tlogTheirs.stats)}`);
  }
  if (tlog.ours !== rx.ours) problems.push(`received.tlog holds ${tlog.ours} frames, the stream ${rx.ours}`);
  for (const r of [rx, tx, tlog]) {
    if (r.ours === 0) problems.push(`${r.label}: our parser found no frame`);
    if (r.ours !== r.theirs) problems.push(`${r.label}: frame counts differ`);
    if (r.disagreements > 0) problems.push(`${r.label}: ${r.disagreements} frame(s) disagree:\n${frames.describeDiffs(r.diffs)}`);
    if (r.nodeBadSignatures > 0 || r.oursUnverified > 0) problems.push(`${r.label}: bad signatures`);
    if (r.signed === 0) problems.push(`${r.label}: no signed frame to check`);
    if (r.summary.crc_errors > 0 || r.summary.signature_failures > 0) {
      problems.push(`${r.label}: our parser refused frames: ${JSON.stringify(r.summary)}`);
    }
  }
  const live = gs.decoder.stats();
  if (live.crc_errors > 0 || live.unknown > 0) problems.push(`node-mavlink live: ${JSON.stringify(live)}`);
  if (!/commands refused unsigned 1, param sets refused unsigned 1, bad signatures 1$/.test(summary)) {
    problems.push(`the firmware should count one unsigned command, one unsigned PARAM_SET and one ` +
                  `bad signature: '${summary}'`);
  }
  if (problems.length > 0) fail(problems.join('\n'));
  console.log(`PASS: ${steps.length} exchanges with the firmware, and node-mavlink decodes both ` +
              'directions exactly as we do');
}

main().catch((e) => fail(e.stack || e.message));
