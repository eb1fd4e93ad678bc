/*---------------------------------------------------------------------------*\
    nscdFoam: OpenFOAM + Non-Smooth Contact Dynamics for immersed granular flows
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    The one place where nscdFoam's OpenFOAM code adapts to OpenFOAM versions.
    Supported: openfoam.com (ESI) v1912 and later, where wmake defines OPENFOAM
    as the API number (1912, 2006, ...). Every version guard goes here.

\*---------------------------------------------------------------------------*/

#ifndef nscdOpenFOAMVersion_H
#define nscdOpenFOAMVersion_H

#if !defined(OPENFOAM) || (OPENFOAM < 1912)
    #error "nscdFoam needs openfoam.com (ESI) OpenFOAM v1912 or later"
#endif

#endif
