/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: symbol visibility. The library is built with -fvisibility=hidden; only
 * declarations marked SPALL_API are exported from the shared library. */
#ifndef SPALL_EXPORT_H
#define SPALL_EXPORT_H

#if defined(SPALL_BUILDING_SHARED) && defined(__GNUC__)
#define SPALL_API __attribute__((visibility("default")))
#else
#define SPALL_API
#endif

#endif
