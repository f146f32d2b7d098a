export { mountMatrixCheck, mountMatrixCheck as mount } from './view.js';
