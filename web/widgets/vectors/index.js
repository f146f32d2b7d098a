export { mountVectors, mountVectors as mount } from './view.js';
