// Reads every leg-NN.plan in a folder (uavplan's QGroundControl export) and encodes each of its
// items as a MAVLink 2 MISSION_ITEM_INT with node-mavlink's message definitions, the way a ground
// station uploads a mission: latitude/longitude as 1e7 integers, the command and frame checked
// against MAVLink's enums, the packet decoded again and compared field by field.
// Usage: node mavlink_check.mjs DIR      (exit 0: all encoded; 1: a problem, printed)
import { createRequire } from 'node:module';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

const require = createRequire(import.meta.url);
const { common, MavLinkProtocolV2 } = require('node-mavlink');

const dir = process.argv[2];
if (!dir) {
  console.error('usage: node mavlink_check.mjs DIR');
  process.exit(2);
}
const legs = readdirSync(dir).filter((f) => /^leg-\d{2,}\.plan$/.test(f)).sort();
const problems = [];
const fail = (where, what) => problems.push(`${where}: ${what}`);
const int32 = (v) => Number.isInteger(v) && v >= -(2 ** 31) && v < 2 ** 31;
const f32 = (v) => Math.fround(v);
const sameFloat = (a, b) => (Number.isNaN(a) && Number.isNaN(b)) || a === b;

let items = 0;
const protocol = new MavLinkProtocolV2(255, 190);
for (const leg of legs) {
  const plan = JSON.parse(readFileSync(join(dir, leg), 'utf8'));
  const list = plan.mission.items;
  if (list.length === 0) fail(leg, 'no items');
  list.forEach((item, seq) => {
    const where = `${leg} item ${seq + 1}`;
    if (common.MavCmd[item.command] === undefined) fail(where, `command ${item.command} is not a MAV_CMD`);
    if (common.MavFrame[item.frame] === undefined) fail(where, `frame ${item.frame} is not a MAV_FRAME`);
    if (item.params.length !== 7) fail(where, 'params must hold 7 values');
    const [p1, p2, p3, p4, lat, lon, alt] = item.params.map((v) => (v === null ? NaN : v));
    if (!(lat >= -90 && lat <= 90 && lon >= -180 && lon <= 180)) fail(where, `lat/lon ${lat}, ${lon}`);
    const msg = new common.MissionItemInt();
    Object.assign(msg, {
      targetSystem: 1, targetComponent: 1, seq, frame: item.frame, command: item.command,
      current: seq === 0 ? 1 : 0, autocontinue: item.autoContinue ? 1 : 0,
      param1: p1, param2: p2, param3: p3, param4: p4,
      x: Math.round(lat * 1e7), y: Math.round(lon * 1e7), z: alt, missionType: 0,
    });
    if (!int32(msg.x) || !int32(msg.y)) fail(where, 'lat/lon do not fit int32 at 1e7');
    const packet = protocol.serialize(msg, seq & 0xff);
    const header = protocol.header(packet);
    if (header.msgid !== common.MissionItemInt.MSG_ID) fail(where, `msgid ${header.msgid}`);
    const back = protocol.data(protocol.payload(packet), common.MissionItemInt);
    for (const k of ['seq', 'frame', 'command', 'x', 'y', 'autocontinue']) {
      if (back[k] !== msg[k]) fail(where, `${k} decoded as ${back[k]}, sent ${msg[k]}`);
    }
    for (const k of ['param1', 'param2', 'param3', 'param4', 'z']) {
      if (!sameFloat(back[k], f32(msg[k]))) fail(where, `${k} decoded as ${back[k]}, sent ${msg[k]}`);
    }
    // 1e-7 degrees is 11 mm: the integer encoding loses no more than half of that.
    if (Math.abs(back.x / 1e7 - lat) > 0.5e-7 + 1e-12) fail(where, 'latitude rounding');
    items += 1;
  });
  if (list[0]?.command !== 22) fail(leg, 'does not start with NAV_TAKEOFF (22)');
  if (list.at(-1)?.command !== 21) fail(leg, 'does not end with NAV_LAND (21)');
}
if (legs.length === 0) fail(dir, 'no leg-NN.plan files');
if (problems.length > 0) {
  for (const p of problems) console.error(p);
  process.exit(1);
}
console.log(`mavlink_check: ${legs.length} legs, ${items} items encoded as MISSION_ITEM_INT ` +
            `(node-mavlink ${require('node-mavlink/package.json').version})`);
