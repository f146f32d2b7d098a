// What the page says about gimbal lock, from the core's GIMBAL_LOCK warning
// (contract v1.2). At exact lock (params.exact: the second angle at its
// singular value to working precision) the split of the first and third
// angle is not unique and the third is 0; elsewhere in the 1e-7 rad band the
// angles are the only ones that reproduce the rotation, but ill-conditioned:
// a tiny change of the rotation moves the first and third a lot while their
// sum (params.sum) or difference stays. The first and third axes then lie
// along one line: pointing the same way where the sum is what stays, the
// opposite way where the difference is.
import { registerZh } from './i18n.js';

registerZh({ 'the sum': '和', 'the difference': '差' });

// The GIMBAL_LOCK warning of an analysis, or null.
export const lockWarning = (analysis) => ((analysis && analysis.warnings) || []).find((w) => w.code === 'GIMBAL_LOCK') || null;

// "the sum" or "the difference", in the language of t: what stays.
export const combination = (warning, t) => (warning.params.sum ? t('the sum') : t('the difference'));
