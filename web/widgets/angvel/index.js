export { mountAngVel, mountAngVel as mount } from './view.js';
