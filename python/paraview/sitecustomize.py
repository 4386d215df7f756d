"""Put on PYTHONPATH by scripts/paraview-gaitscope: ParaView 5.11's Python plugin loader
(paraview/detail/pythonalgorithm.py) calls inspect.getargspec, which Python 3.11 removed;
restore it as getfullargspec before any plugin loads."""
import inspect

if not hasattr(inspect, "getargspec"):
    inspect.getargspec = inspect.getfullargspec
