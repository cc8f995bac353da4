// The fixture of tests/study/test_report.py: the default study made small (16^2 and 24^2,
// t = 0.1) and viscous (Re 100, so that the report's viscous floor has a value).
name    default;
title   "WC-TGV at Mach 0.1, Re 100: OpenFOAM and SPH, classic and wc initial state";
scene
{
    mach            0.1;
    reynolds        100;
    endTime         0.1;
    writeInterval   0.02;
    sph { shifting true; }
}
vary
{
    cells           (16 24);
    initialState    (classic wc);
}
solvers (openfoam sph);
figures (centrePressure ke convergence workPrecision stability contours);
