"""Opens a run's run.xdmf with ParaView's XDMF reader and prints what it sees.
Optional (ParaView is not a capsim dependency): apt-get install paraview, then
  pvpython --force-offscreen-rendering scripts/paraview_check.py OUTDIR/run.xdmf
"""
import sys

from paraview.simple import XDMFReader, servermanager

reader = XDMFReader(FileNames=[sys.argv[1]])
reader.UpdatePipelineInformation()
steps = reader.TimestepValues
reader.UpdatePipeline(steps[-1])
data = servermanager.Fetch(reader)
arrays = [data.GetPointData().GetArrayName(i) for i in range(data.GetPointData().GetNumberOfArrays())]
print(f"{len(steps)} frames, {data.GetNumberOfPoints()} particles, point arrays: {', '.join(arrays)}")
