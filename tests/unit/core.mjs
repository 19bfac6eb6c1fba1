// The core's number rule in Node, installed as the page installs it when its module has loaded
// (www/main.js → www/format.js setNumberRule): the unit tests read numbers as users do. Needs
// the built module (./build.sh, which `./build.sh test` runs before these tests).
import { readFileSync } from 'node:fs';
import { initSync, formatNumber, formatFixed } from '../../www/pkg/tablet_crushing_lab.js';
import { setNumberRule } from '../../www/format.js';

initSync({ module: readFileSync(new URL('../../www/pkg/tablet_crushing_lab_bg.wasm', import.meta.url)) });
setNumberRule({ number: formatNumber, fixed: formatFixed });
