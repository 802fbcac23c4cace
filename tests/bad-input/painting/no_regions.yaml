picture: rock.png
