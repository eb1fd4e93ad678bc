// SPDX-License-Identifier: GPL-3.0-or-later
// The process's heap in use, counted at every allocation (heapCounter.cpp): a
// deterministic measure of the memory a System holds, where getrusage's max RSS
// also carries code pages, the allocator's retained pages and the host's paging.
#pragma once

bool heapCounterActive();   // false where the counter cannot interpose (not glibc)
long long heapLiveBytes();  // bytes allocated and not yet freed
long long heapPeakBytes();  // the largest heapLiveBytes() since the last reset
void heapResetPeak();       // peak := live
