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

const fs = require('fs');
const path = require('path');
const frames = require('./lib/frames');
const { fail, parseArgs, freshDir, writeKey, Child, runOk } = require('./lib/harness');
const {
  STATE_PAUSED, STATE_ABORTED, CMD_PAUSE_RESUME, CMD_ABORT, CMD_SAVE_MAP, MAV_RESULT_ACCEPTED,
  MAV_RESULT_DENIED, MAV_PARAM_TYPE_INT32, MAV_PARAM_TYPE_REAL32, MAV_STATE_ACTIVE, bindUdp,
  GroundStation, heartbeat, paramSet, paramRead, command, int32AsFloat, isValue, isAck,
  isHeartbeat, requestAllParams, compareCapture, captureProblems, decodeOwn,
} = require('./lib/ground_station');

async function conversation(gs, out) {
  const first = await gs.expect('a HEARTBEAT from the firmware', isHeartbeat(() => true), 60000);
  const target = { sysid: first.sysid, compid: first.compid };
  const steps = [];
  const step = (text) => { steps.push(text); console.log(`ok: ${text}`); };

  gs.send(heartbeat());
  const byName = await requestAllParams(gs, target);
  const count = byName.size;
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

async function main() {
  const args = parseArgs(process.argv.slice(2), ['firmware', 'dump', 'world', 'work']);
  const work = freshDir(args.work);
  const out = path.join(work, 'out');
  const keyFile = path.join(work, 'key.bin');
  const key = writeKey(keyFile);

  const socket = await bindUdp();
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
  for (const r of [rx, tx, tlog]) problems.push(...captureProblems(r));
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
