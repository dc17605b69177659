# Opens a snapshot series with ParaView's default reader for .xdmf (Xdmf3ReaderS in 5.11) and
# prints its points and cells: run by tests/analysis/pipeline_test.cpp when pvpython is there.
import sys

from paraview.simple import OpenDataFile, servermanager

reader = OpenDataFile(sys.argv[1])
times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
reader.UpdatePipeline(time=times[-1])  # the last snapshot of the series
data = servermanager.Fetch(reader)
while hasattr(data, "GetNumberOfBlocks") and not hasattr(data, "GetNumberOfCells"):
    data = data.GetBlock(0)
print("reader", reader.GetXMLName())
print("points", data.GetNumberOfPoints(), "cells", data.GetNumberOfCells())
