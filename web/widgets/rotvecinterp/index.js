export { mountRotvecInterp, mountRotvecInterp as mount } from './view.js';
