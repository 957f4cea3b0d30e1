# The sparse OpenVDB cache of the canvas field (issue 3). Only these sources see OpenVDB.
