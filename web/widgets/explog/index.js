export { mountExpLog, mountExpLog as mount } from './view.js';
