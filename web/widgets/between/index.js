export { mountBetween, mountBetween as mount } from './view.js';
