picture: rock.png
[regions]: []
