"""The fast-time shell around the decision: batched encounter simulation
(``simulate``), simulated sensors (``perception``), metrics, the evaluator and
its Dask distribution, and the encounter figure."""
