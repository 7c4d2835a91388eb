// placeholder until bench/accuracy_cost --table writes it
constexpr StepRow kStepStudy[] = {
    {0.02, 9.700e-04, 1e-6, 1.841e-03, 1e-6, 1.093e-01, 1.833e-01},
    {0.5, 2.204e-02, 1e-5, 5.154e-02, 1e-6, 2.837e-01, 2.613e-02},
};
constexpr CurvatureRow kCurvatureStudy[] = {
    {0.01, 1.066e-04, 8.780e-04},
    {1, 1.235e-01, 2.350e-01},
};
constexpr SearchRow kSearchStudy[] = {
    {SearchMethod::Nbs, 1.000},
    {SearchMethod::Grid, 1.444},
    {SearchMethod::AllPairs, 0.941},
};
