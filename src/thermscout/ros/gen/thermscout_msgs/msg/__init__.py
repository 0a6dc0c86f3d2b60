from ._Alarm import *
from ._Victim import *
from ._VictimArray import *
