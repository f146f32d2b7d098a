'use strict';
// Errors of rl.batch that JavaScript finds itself (the arrays' shapes and
// the buffers' lives); the bad items the core finds are in arguments.cjs
// (BATCH_ITEM_*). Sentences: js/messages/batch.cjs.

module.exports = {
  codes: {
    BATCH_OUT_OF_MEMORY: { from: 'js', params: { function: 'text', argument: 'text', length: 'int' } },
    BATCH_ALLOC_LENGTH: { from: 'js', params: { function: 'text', argument: 'text' } },
    BATCH_BUFFER_FREED: { from: 'js', params: { function: 'text', argument: 'text' } },
    BATCH_FREED_TWICE: { from: 'js', params: { function: 'text', argument: 'text' } },
    BATCH_LENGTH_NOT_MULTIPLE: { from: 'js', params: { function: 'text', argument: 'text', length: 'int', per: 'int' } },
    BATCH_COUNTS_DIFFER: {
      from: 'js',
      params: { function: 'text', argument: 'text', count: 'int', other: 'text', otherCount: 'int' },
    },
    BATCH_OUT_LENGTH: { from: 'js', params: { function: 'text', argument: 'text', length: 'int', count: 'int', needed: 'int' } },
    BATCH_OUT_VIEW: { from: 'js', params: { function: 'text', argument: 'text' } },
    BATCH_INTERNAL: { from: 'js', params: { function: 'text', argument: 'text' } },
  },
};
