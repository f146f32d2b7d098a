export { mountRodrigues, mountRodrigues as mount } from './view.js';
