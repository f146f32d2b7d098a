export { mountSwingTwist, mountSwingTwist as mount } from './view.js';
