"""Studies built on fast time: the encounter generator, GA training, the
paper's result sets, the risk-ratio report and the SITL demo."""
