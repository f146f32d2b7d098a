// ES module entry for Node: import { loadRotLab } from 'rotlab'.
import cjs from './index.cjs';

export const { loadRotLab } = cjs;
export default loadRotLab;
