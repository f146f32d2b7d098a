'use strict';
// The sentences of wire/codes/batch.cjs: rl.batch's arrays and buffers.

module.exports = {
  templates: {
    BATCH_OUT_OF_MEMORY: {
      en: '{function}: out of memory for {length} numbers ({argument})',
      zh: '{function}：内存不足，放不下 {length} 个数（{argument}）',
    },
    BATCH_ALLOC_LENGTH: {
      en: '{function}: {argument} must be a non-negative integer',
      zh: '{function}：{argument} 必须是非负整数',
    },
    BATCH_BUFFER_FREED: {
      en: '{function}: {argument} is a buffer that has been freed',
      zh: '{function}：{argument} 是一个已经释放的缓冲区',
    },
    BATCH_FREED_TWICE: {
      en: '{function}: {argument} has already been freed',
      zh: '{function}：{argument} 已经释放过了',
    },
    BATCH_LENGTH_NOT_MULTIPLE: {
      en: '{function}: {argument} has length {length}, which is not a multiple of {per}',
      zh: '{function}：{argument} 的长度为 {length}，不是 {per} 的倍数',
    },
    BATCH_COUNTS_DIFFER: {
      en: '{function}: {argument} has {count} items but {other} has {otherCount}',
      zh: '{function}：{argument} 有 {count} 项，而 {other} 有 {otherCount} 项',
    },
    BATCH_OUT_LENGTH: {
      en: '{function}: {argument} has length {length}, but {count} items need {needed}',
      zh: '{function}：{argument} 的长度为 {length}，但 {count} 项需要 {needed}',
    },
    BATCH_OUT_VIEW: {
      en: '{function}: pass the buffer itself as {argument}, not its .array',
      zh: '{function}：请把缓冲区本身作为 {argument} 传入，而不是它的 .array',
    },
    BATCH_INTERNAL: {
      en: '{function}: internal error: a part of {argument} failed alone but not with the rest',
      zh: '{function}：内部错误：{argument} 的一部分单独失败，与其余部分一起时却没有',
    },
  },
};
