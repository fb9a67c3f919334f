import init, * as core from '../pkg/xform3d.js';
import { mountRotateAxis } from './panels/rotate-axis.js';

async function start() {
  const status = document.getElementById('status');
  try {
    await init();
  } catch (err) {
    if (status) status.textContent = `The calculator could not start: ${err}`;
    return;
  }
  mountRotateAxis(core, document.getElementById('panel-rotate-axis'));
  document.body.dataset.ready = 'true';
}

start();
